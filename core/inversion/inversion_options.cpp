#include "core/inversion/inversion_options.h"

#include <cmath>
#include <sstream>
#include <string>

#include "geometry/error.h"

namespace meshinv::inversion {

void use_vgg_weights(InversionOptions& options, const std::string& path) {
  options.vgg_weights = path;
  options.losses.chamfer_texture_feature.enabled = true;
}

void set_reverse_texture_weight(InversionOptions& options, double weight) {
  options.losses.chamfer_texture_pixel_reverse = {weight > 0, weight};
}

void validate(const InversionOptions& options) {
  if (options.image_size < 8) {
    throw Error("inversion option image_size must be at least 8, got " +
                std::to_string(options.image_size));
  }
  if (options.iterations.empty() || options.iterations.size() > kStageIterations.size()) {
    throw Error("inversion option iterations must list 1 to 4 stages, got " +
                std::to_string(options.iterations.size()));
  }
  for (const int n : options.iterations) {
    if (n < 0 || n > kMaxStageIterations) {
      throw Error("inversion option iterations must be in [0, " +
                  std::to_string(kMaxStageIterations) + "] per stage, got " + std::to_string(n));
    }
  }
  for (const auto* rates : {&options.latent_learning_rates, &options.pose_learning_rates}) {
    if (rates->size() < options.iterations.size()) {
      throw Error("inversion options need a learning rate for each of the " +
                  std::to_string(options.iterations.size()) + " stages");
    }
    for (const float rate : *rates) {
      if (!(rate > 0) || !std::isfinite(rate)) {
        throw Error("inversion learning rates must be positive and finite");
      }
    }
  }
  if (options.init_samples < 0 || options.init_samples > kMaxInitSamples) {
    throw Error("inversion option init_samples must be in [0, " + std::to_string(kMaxInitSamples) +
                "], got " + std::to_string(options.init_samples));
  }
  if (options.init_finalists < 0 || options.init_finalists > kMaxInitSamples) {
    throw Error("inversion option init_finalists must be in [0, " +
                std::to_string(kMaxInitSamples) + "], got " +
                std::to_string(options.init_finalists));
  }
  if (options.threads < 0 || options.threads > kMaxThreads) {
    throw Error("inversion option threads must be in [0, " + std::to_string(kMaxThreads) +
                "] (0: all), got " + std::to_string(options.threads));
  }
  const EarlyStopOptions& stop = options.early_stop;
  if (!(stop.tolerance >= 0) || !std::isfinite(stop.tolerance)) {
    throw Error("the early-stop tolerance must be finite and ≥ 0, got " +
                std::to_string(stop.tolerance));
  }
  if (stop.window < 1 || stop.window > kMaxStageIterations) {
    throw Error("the early-stop window must be in [1, " + std::to_string(kMaxStageIterations) +
                "] iterations, got " + std::to_string(stop.window));
  }
  const CameraSearchOptions& search = options.camera_search;
  if (search.azimuths < 1 || search.elevations_degrees.empty() || search.scale_factors.empty() ||
      search.refine_iterations < 0) {
    throw Error("camera search needs at least one azimuth, elevation and scale factor");
  }
  const RefinementOptions& refine = options.refinement;
  if (refine.iterations < 0 || refine.iterations > kMaxStageIterations) {
    throw Error("refinement iterations must be in [0, " + std::to_string(kMaxStageIterations) +
                "] (0: no refinement), got " + std::to_string(refine.iterations));
  }
  for (const double weight :
       {refine.smoothness_weight, refine.residual_weight, refine.silhouette_weight}) {
    if (!(weight >= 0) || !std::isfinite(weight)) {
      throw Error("refinement weights must be finite and ≥ 0, got " + std::to_string(weight));
    }
  }
  for (const float sharpness : {options.soft_silhouette_sharpness, refine.silhouette_sharpness}) {
    if (!(sharpness > 0) || !std::isfinite(sharpness)) {
      throw Error("soft silhouette sharpness must be positive and finite, got " +
                  std::to_string(sharpness));
    }
  }
  for (const float rate : {refine.learning_rate, refine.pose_learning_rate}) {
    if (!(rate > 0) || !std::isfinite(rate)) {
      throw Error("refinement learning rates must be positive and finite");
    }
  }
  loss::validate(options.losses);
}

std::vector<int> parse_stage_iterations(const std::string& text) {
  const Error invalid("expected 1 to " + std::to_string(kStageIterations.size()) +
                      " comma-separated iteration counts ≥ 0, got '" + text + "'");
  std::vector<int> stages;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    size_t used = 0;
    int n = -1;
    try {
      n = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size() || item.empty() || n < 0) throw invalid;
    stages.push_back(n);
  }
  if (stages.empty() || stages.size() > kStageIterations.size()) throw invalid;
  return stages;
}

}  // namespace meshinv::inversion
