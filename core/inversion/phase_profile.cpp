#include "core/inversion/phase_profile.h"

#include <ctime>

namespace meshinv::inversion {

const char* objective_phase_name(ObjectivePhase phase) {
  switch (phase) {
    case ObjectivePhase::generator_forward:
      return "generator forward";
    case ObjectivePhase::decode_and_project:
      return "output copies, decode, project";
    case ObjectivePhase::mask_loss:
      return "Chamfer mask term";
    case ObjectivePhase::render:
      return "render";
    case ObjectivePhase::image_losses:
      return "pixel Chamfer term (+ image baselines, latent, smoothness)";
    case ObjectivePhase::render_backward:
      return "render backward";
    case ObjectivePhase::geometry_backward:
      return "gradient copy, projection, smoothness, decoder adjoints";
    case ObjectivePhase::generator_backward:
      return "generator VJP to z";
  }
  return "?";
}

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

void PhaseProfile::start(bool enabled) {
  enabled_ = enabled;
  if (!enabled_) return;
  wall_ = Clock::now();
  cpu_ = process_cpu_seconds();
  thread_cpu_ = thread_cpu_seconds();
}

void PhaseProfile::lap(ObjectivePhase phase) {
  if (!enabled_) return;
  const Clock::time_point wall = Clock::now();
  const double cpu = process_cpu_seconds(), thread_cpu = thread_cpu_seconds();
  PhaseTime& time = times_[size_t(phase)];
  time.wall_seconds += std::chrono::duration<double>(wall - wall_).count();
  time.cpu_seconds += cpu - cpu_;
  time.calling_thread_cpu_seconds += thread_cpu - thread_cpu_;
  ++time.calls;
  wall_ = wall;
  cpu_ = cpu;
  thread_cpu_ = thread_cpu;
}

}  // namespace meshinv::inversion
