// End-to-end inversion time by stage on a synthetic photo (a sample of the same random-weights
// generator), for the small test configuration or the official architecture (13.06 M
// parameters, 512² texture). Prints the measured phases and, from their per-evaluation cost, the
// time the reference's defaults (500 candidates, 4 × 50 iterations) take, then where one
// optimisation iteration's time goes, phase by phase (wall and process CPU of all threads: under
// load the CPU figures are the ones to compare; process / main-thread CPU is the parallel speed-up
// reached). Measures the second of two identical inversions (the first warms the buffers).
// Usage: inversion_timing (small|official) [init_samples=8] [iterations_per_stage=5]
//        [init_finalists=10]
#include <malloc.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "core/inversion/inverter.h"
#include "core/inversion/synthetic_photo.h"
#include "core/prior/latent_sampling.h"
#include "core/render/turntable.h"
#include "tests/core/inversion/small_generator.h"

using namespace meshinv;
using namespace meshinv::inversion;

int main(int argc, char** argv) {
  // As meshinv does at start-up (tools/meshinv.cpp): freed buffers stay in the heap, so the
  // per-iteration buffers are not page-faulted afresh on every call. MESHINV_NO_MALLOPT=1 measures
  // without it.
  if (!std::getenv("MESHINV_NO_MALLOPT")) {
    mallopt(M_MMAP_MAX, 0);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
  }
  const bool official = argc > 1 && std::strcmp(argv[1], "official") == 0;
  const prior::GeneratorConfig config =
      official ? prior::GeneratorConfig() : test::small_inversion_config();
  auto generator = std::make_unique<prior::Generator>(config);
  generator->initialize_weights(1);
  WeakPerspectiveCamera<float> camera = render::turntable_views(12)[1].camera;
  camera.scale = 0.55f;
  const nn::Tensor z = prior::sample_latent(1, config.latent_dim, 2, std::nullopt);
  const SyntheticPhoto photo =
      render_generator_sample(*generator, z, {1}, camera, kInversionImageSize);
  InversionOptions options;
  options.init_samples = argc > 2 ? std::atoi(argv[2]) : 8;
  const int per_stage = argc > 3 ? std::atoi(argv[3]) : 5;
  if (argc > 4) options.init_finalists = std::atoi(argv[4]);
  options.iterations = {per_stage, per_stage, per_stage, per_stage};
  Inverter inverter(std::move(generator), options);
  // The figures are the second photo's of a batch: the first call's buffers are page-faulted
  // into place once (~15 µs per 4 KiB page here, build-notes §7), a cost MESHINV_ONE_RUN=1 shows.
  if (!std::getenv("MESHINV_ONE_RUN"))
    inverter.invert(prepare_photo(photo.photo, photo.mask), 1, std::nullopt);
  const InversionResult r =
      inverter.invert(prepare_photo(photo.photo, photo.mask), 1, std::nullopt);
  // Extrapolation: every candidate screened (or fully scored without screening), then the
  // finalists by the full objective.
  const int screened = r.init_finalists < options.init_samples ? options.init_samples : 0;
  const double per_screened = r.timings.screening / std::max(1, screened);
  const double per_finalist =
      (r.timings.initialisation - r.timings.screening) / std::max(1, r.init_finalists);
  const int reference_finalists =
      screened > 0 ? std::min(options.init_finalists, kInitSamples) : kInitSamples;
  const double per_iteration = r.timings.optimisation / std::max(1, 4 * per_stage);
  const double initialisation =
      (screened > 0 ? kInitSamples * per_screened : 0.0) + reference_finalists * per_finalist;
  std::printf("model: %s\n", official ? "official architecture (random weights)" : "small");
  std::printf("| phase | measured | per unit | at the reference's defaults |\n|---|---|---|---|\n");
  std::printf("| pre-processing | %.3f s | | %.3f s |\n", r.timings.prepare, r.timings.prepare);
  std::printf("| camera search (mean shape, mask loss) | %.3f s | %d hypotheses | %.3f s |\n",
              r.timings.camera, r.camera_estimate->hypotheses, r.timings.camera);
  if (screened > 0) {
    std::printf(
        "| z screening (%d candidates, mesh branch) | %.3f s | %.2f ms / candidate | "
        "%.1f s (%d) |\n",
        screened, r.timings.screening, 1e3 * per_screened, kInitSamples * per_screened,
        kInitSamples);
  }
  std::printf(
      "| z by the full objective (%d candidates) | %.3f s | %.1f ms / candidate | %.1f s (%d) |\n",
      r.init_finalists, r.timings.initialisation - r.timings.screening, 1e3 * per_finalist,
      reference_finalists * per_finalist, reference_finalists);
  std::printf("| optimisation (%d iterations) | %.3f s | %.1f ms / iteration | %.1f s (200) |\n",
              4 * per_stage, r.timings.optimisation, 1e3 * per_iteration, 200 * per_iteration);
  std::printf("| total | %.3f s | | %.1f s |\n", r.timings.total,
              r.timings.prepare + r.timings.camera + initialisation + 200 * per_iteration);
  std::printf(
      "\nprocess CPU seconds (all threads): prepare %.3f, camera %.3f, initialisation "
      "%.3f (screening %.3f), optimisation %.3f, total %.3f\n",
      r.cpu_timings.prepare, r.cpu_timings.camera, r.cpu_timings.initialisation,
      r.cpu_timings.screening, r.cpu_timings.optimisation, r.cpu_timings.total);

  const PhaseProfile& profile = inverter.iteration_profile();
  const int iterations = profile[ObjectivePhase::generator_forward].calls;
  if (iterations == 0) return 0;
  std::printf(
      "\none optimisation iteration, by phase (mean of %d; parallel speed-up = process CPU /\n"
      "main-thread CPU, what the phase reaches on idle cores):\n",
      iterations);
  std::printf(
      "| phase | wall ms | CPU ms | main-thread CPU ms | parallel speed-up |\n"
      "|---|---|---|---|---|\n");
  const auto row = [&](const char* name, double wall_seconds, double cpu_seconds,
                       double main_seconds) {
    std::printf("| %s | %.1f | %.1f | %.1f | %.2f |\n", name, 1e3 * wall_seconds / iterations,
                1e3 * cpu_seconds / iterations, 1e3 * main_seconds / iterations,
                main_seconds > 0 ? cpu_seconds / main_seconds : 0);
  };
  PhaseTime sum;
  for (int k = 0; k < kObjectivePhaseCount; ++k) {
    const PhaseTime& t = profile[ObjectivePhase(k)];
    row(objective_phase_name(ObjectivePhase(k)), t.wall_seconds, t.cpu_seconds,
        t.calling_thread_cpu_seconds);
    sum.wall_seconds += t.wall_seconds;
    sum.cpu_seconds += t.cpu_seconds;
    sum.calling_thread_cpu_seconds += t.calling_thread_cpu_seconds;
  }
  double loop_wall = 0, loop_cpu = 0;  // the stages' iterations, without the start's evaluation
  for (const StageLog& stage : r.stages) {
    loop_wall += stage.seconds;
    loop_cpu += stage.cpu_seconds;
  }
  std::printf("| Adam, state copies, progress (the rest of the loop) | %.1f | %.1f | | |\n",
              1e3 * (loop_wall - sum.wall_seconds) / iterations,
              1e3 * (loop_cpu - sum.cpu_seconds) / iterations);
  row("**iteration** (the phases)", sum.wall_seconds, sum.cpu_seconds,
      sum.calling_thread_cpu_seconds);
  return 0;
}
