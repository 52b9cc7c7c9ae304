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

JobPercentMeter::JobPercentMeter(const Report& report, const inversion::InversionOptions& options,
                                 bool estimates_camera, int start, int end)
    : report_(report), job_(options, estimates_camera), start_(start), end_(end) {}

void JobPercentMeter::report(int percent, const std::string& what) {
  percent = std::clamp(percent, last_percent_, 100);
  if (percent == last_percent_ && what == last_what_) return;
  last_percent_ = percent;
  last_what_ = what;
  if (report_ && !report_(percent, what)) stop_ = true;
}

void JobPercentMeter::operator()(const inversion::Progress& p) {
  report(start_ + int(job_.fraction(p) * (end_ - start_)), JobProgress::describe(p));
  if (job_.ends_inversion(p)) report(end_, "writing the mesh, texture and report");
}

}  // namespace meshinv::reconstruction
