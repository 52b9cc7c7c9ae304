#pragma once
// Wall-clock and process CPU seconds (all threads) spent in the phases of a repeated computation,
// summed over calls: where one inversion iteration's time goes (bench/inversion_timing prints it).
// A lap costs two clock reads (~1 µs), so the profile stays on in the product.
#include <array>
#include <chrono>

namespace meshinv::inversion {

// The phases of one InversionObjective::evaluate() with its gradient, in call order.
enum class ObjectivePhase {
  generator_forward,   // z → texture and mesh map
  decode_and_project,  // output copies, mesh map → vertices → NDC
  mask_loss,           // Chamfer mask term and its NDC gradient
  render,              // DIB-R forward at the image size
  image_losses,        // pixel Chamfer (and the baselines) with their image gradients
  render_backward,     // image gradient → NDC and texture gradients
  geometry_backward,   // NDC → vertices and camera, smoothness, vertices → mesh map
  generator_backward,  // VJP to z (texture and mesh branches)
};
inline constexpr int kObjectivePhaseCount = 8;
const char* objective_phase_name(ObjectivePhase phase);

struct PhaseTime {
  double wall_seconds = 0, cpu_seconds = 0;
  // Of the calling thread alone: with OpenMP's passive wait, process / calling-thread CPU is the
  // speed-up the phase's parallel sections reach on idle cores, whatever the machine's load.
  double calling_thread_cpu_seconds = 0;
  int calls = 0;
};

// Process CPU seconds of all threads so far (CLOCK_PROCESS_CPUTIME_ID).
double process_cpu_seconds();
// CPU seconds of the calling thread so far (CLOCK_THREAD_CPUTIME_ID).
double thread_cpu_seconds();

// Wall-clock and process CPU seconds since construction.
class Stopwatch {
 public:
  Stopwatch() : wall_(std::chrono::steady_clock::now()), cpu_(process_cpu_seconds()) {}
  double wall() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_).count();
  }
  double cpu() const { return process_cpu_seconds() - cpu_; }

 private:
  std::chrono::steady_clock::time_point wall_;
  double cpu_;
};

class PhaseProfile {
 public:
  // Begins a call: the next lap() measures from here. A disabled call records nothing.
  void start(bool enabled);
  // Charges the time since start() or the previous lap() to `phase`.
  void lap(ObjectivePhase phase);
  void reset() { times_ = {}; }
  const PhaseTime& operator[](ObjectivePhase phase) const { return times_[size_t(phase)]; }

 private:
  using Clock = std::chrono::steady_clock;
  bool enabled_ = false;
  Clock::time_point wall_;
  double cpu_ = 0, thread_cpu_ = 0;
  std::array<PhaseTime, kObjectivePhaseCount> times_{};
};

}  // namespace meshinv::inversion
