#include "core/reconstruction/job_progress.h"

#include <algorithm>

namespace meshinv::reconstruction {

JobProgress::JobProgress(const inversion::InversionOptions& options, bool estimates_camera) {
  if (estimates_camera)
    phases_.push_back({"camera", double(options.camera_search.refine_iterations)});
  phases_.push_back({"init", double(options.init_samples)});
  for (size_t k = 0; k < options.iterations.size(); ++k) {
    phases_.push_back({"stage " + std::to_string(k + 1), 2.0 * options.iterations[k]});
  }
  // A refinement iteration runs no generator: about half a stage iteration.
  if (options.refinement.iterations > 0) {
    phases_.push_back({"refine", 1.0 * options.refinement.iterations});
  }
  for (const Phase& phase : phases_) total_ += phase.weight;
}

double JobProgress::fraction(const inversion::Progress& progress) const {
  double before = 0, weight = 0;
  for (const Phase& phase : phases_) {
    if (phase.name == progress.phase) {
      weight = phase.weight;
      break;
    }
    before += phase.weight;
  }
  const double step = progress.steps > 0 ? double(progress.step) / progress.steps : 1.0;
  return total_ > 0 ? std::min(1.0, (before + step * weight) / total_) : 1.0;
}

std::string JobProgress::describe(const inversion::Progress& progress) {
  if (progress.phase == "init") return "choosing z among the candidates";
  if (progress.phase == "camera") return "estimating the camera from the mask";
  if (progress.phase == "refine") return "refining the shape past the prior, with the camera";
  return "optimising z and the camera, " + progress.phase;
}

bool JobProgress::ends_inversion(const inversion::Progress& progress) const {
  return progress.phase == phases_.back().name && progress.step == progress.steps;
}

}  // namespace meshinv::reconstruction
