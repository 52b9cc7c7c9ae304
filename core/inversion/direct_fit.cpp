#include "core/inversion/direct_fit.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "core/inversion/final_state.h"
#include "core/inversion/pose_variables.h"
#include "core/inversion/staged_optimisation.h"
#include "core/nn/adam.h"
#include "geometry/error.h"
#include "geometry/template_sphere.h"

namespace meshinv::inversion {
namespace {

// tanh⁻¹ of a start colour; |c| < 1 keeps the logit finite and its gradient alive.
constexpr float kMaxStartColour = 0.95f;

// The uniform start colour in [−1, 1] per channel.
Eigen::Vector3f start_colour(TextureStart start, const PreparedPhoto& photo) {
  Eigen::Vector3f colour = Eigen::Vector3f::Zero();
  if (start == TextureStart::grey) return colour;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double count = 0;
  for (int y = 0; y < photo.mask.height; ++y) {
    for (int x = 0; x < photo.mask.width; ++x) {
      if (photo.mask.at(x, y, 0) < 0.5f) continue;
      for (int c = 0; c < 3; ++c) sum[c] += photo.image.at(x, y, c);
      ++count;
    }
  }
  if (count > 0) colour = (2 * sum / count - Eigen::Vector3d::Ones()).cast<float>();
  return colour.cwiseMax(-kMaxStartColour).cwiseMin(kMaxStartColour);
}

// What the baseline optimises: the half mesh map (zero: the template sphere), the half texture
// logits (uniform) and the pose.
struct DirectVariables {
  DirectVariables(int texture_size, const Eigen::Vector3f& colour,
                  const WeakPerspectiveCamera<float>& camera);
  std::vector<nn::Parameter*> parameters();

  nn::Parameter shape, texture;
  PoseVariables pose;
};

DirectVariables::DirectVariables(int texture_size, const Eigen::Vector3f& colour,
                                 const WeakPerspectiveCamera<float>& camera) {
  shape.resize({1, 3, kDirectMeshMapSize, kDirectMeshMapSize / 2});
  shape.value.set_zero();
  texture.resize({1, 3, texture_size, texture_size / 2});
  const Eigen::Index plane = Eigen::Index(texture_size) * (texture_size / 2);
  for (int c = 0; c < 3; ++c) {
    texture.value.flat().segment(c * plane, plane).setConstant(std::atanh(colour[c]));
  }
  pose.set(camera);
}

std::vector<nn::Parameter*> DirectVariables::parameters() {
  std::vector<nn::Parameter*> parameters = {&shape, &texture};
  for (nn::Parameter* p : pose.parameters()) parameters.push_back(p);
  return parameters;
}

void copy_to_map(const nn::Parameter& parameter, PlanarMap& map) {
  std::copy_n(parameter.value.data(), map.values.size(), map.values.data());
}

void copy_to_gradient(const PlanarMap& map, nn::Parameter& parameter) {
  std::copy_n(map.values.data(), map.values.size(), parameter.gradient.data());
}

}  // namespace

TextureStart parse_texture_start(const std::string& text) {
  if (text == "photo-mean") return TextureStart::photo_mean;
  if (text == "grey") return TextureStart::grey;
  throw Error("texture start must be photo-mean or grey, got '" + text + "'");
}

const char* texture_start_name(TextureStart start) {
  return start == TextureStart::grey ? "grey" : "photo-mean";
}

InversionOptions direct_fit_inversion_options() {
  InversionOptions options;
  options.init_samples = 0;
  options.losses.latent.enabled = false;
  options.losses.smoothness.enabled = true;
  options.losses.smoothness.weight = kDirectSmoothnessWeight;
  options.refinement.iterations = 0;  // the baseline fits the map itself: nothing to refine
  options.early_stop.enabled = false;  // measured on the GAN inversion only
  return options;
}

void validate(const DirectFitOptions& options, size_t stages) {
  if (options.texture_resolution < 4 || options.texture_resolution % 4 != 0) {
    throw Error("no-prior texture size must be a positive multiple of 4, got " +
                std::to_string(options.texture_resolution));
  }
  if (options.template_rings != 16 && options.template_rings != 31) {
    throw Error("no-prior template rings must be 16 or 31, got " +
                std::to_string(options.template_rings));
  }
  for (const auto* rates : {&options.shape_learning_rates, &options.texture_learning_rates}) {
    if (rates->size() < stages) {
      throw Error("no-prior options need a shape and a texture learning rate for each of the " +
                  std::to_string(stages) + " stages");
    }
    for (const float rate : *rates) {
      if (!(rate > 0) || !std::isfinite(rate)) {
        throw Error("no-prior learning rates must be positive and finite");
      }
    }
  }
}

DirectFitter::DirectFitter(const InversionOptions& options, const DirectFitOptions& direct)
    : options_((validate(direct, options.iterations.size()), options)),
      direct_(direct),
      template_(make_template_sphere(direct.template_rings)),
      objective_(template_, direct.texture_resolution, options_) {
  options_.losses.latent.enabled = false;  // there is no z (the report then says so)
  options_.refinement.iterations = 0;      // it fits the mesh map itself: nothing to refine
}

InversionResult DirectFitter::fit(const PreparedPhoto& photo,
                                  const std::optional<WeakPerspectiveCamera<float>>& camera,
                                  const ProgressCallback& progress) {
  const Stopwatch start;
  if (camera && !camera->to_vector().allFinite()) throw Error("the given camera is not finite");
  InversionResult result;
  result.method = InversionMethod::no_prior;
  result.input = photo;
  objective_.set_target(result.input);
  result.timings.prepare = start.wall();
  result.cpu_timings.prepare = start.cpu();

  // Camera: given, or searched exactly as the inversion does, on the start shape (the sphere).
  Stopwatch phase;
  if (camera) {
    result.initial_camera = *camera;
  } else {
    if (progress) progress({"camera", 0, 1, 0});
    result.camera_estimate =
        estimate_camera(objective_.decoder().template_vertices(), objective_.mask_loss(),
                        options_.camera_search, options_.quaternion_mode);
    result.initial_camera = result.camera_estimate->camera;
    if (progress) progress({"camera", 1, 1, result.camera_estimate->refined_loss});
  }
  result.timings.camera = phase.wall();
  result.cpu_timings.camera = phase.cpu();

  optimise(progress, result);
  result.timings.total = start.wall();
  result.cpu_timings.total = start.cpu();
  return result;
}

void DirectFitter::optimise(const ProgressCallback& progress, InversionResult& result) {
  // The variables: zero displacement, a uniform texture, the camera as the inversion holds it.
  const int size = kDirectMeshMapSize, texture_size = direct_.texture_resolution;
  DirectVariables variables(texture_size, start_colour(direct_.texture_start, result.input),
                            result.initial_camera);
  nn::AdamOptions map_options;
  map_options.beta1 = kDirectMapAdamBeta1;
  map_options.beta2 = kDirectMapAdamBeta2;
  nn::Adam shape_adam({&variables.shape}, map_options);
  nn::Adam texture_adam({&variables.texture}, map_options);
  nn::Adam pose_adam(variables.pose.parameters(), inversion_adam_options());

  // The baseline tunes a given camera too, as the reference does: its sphere reaches the outline
  // only slowly, and the camera's scale helps it there (camera_fine_tuning.h is the inversion's).
  result.camera_fine_tuned = options_.camera_fine_tuning != CameraFineTuning::off;
  StagedProblem problem;
  problem.variables = variables.parameters();
  problem.early_stop = options_.early_stop;
  problem.adams = {{&shape_adam, direct_.shape_learning_rates},
                   {&texture_adam, direct_.texture_learning_rates},
                   {&pose_adam, options_.pose_learning_rates, &StageLog::pose_learning_rate,
                    result.camera_fine_tuned}};
  PlanarMap half_map(3, size, size / 2), logits(3, texture_size, texture_size / 2);
  problem.evaluate = [&](bool gradient) {
    copy_to_map(variables.shape, half_map);
    copy_to_map(variables.texture, logits);
    const DirectObjectiveValue& value =
        objective_.evaluate(half_map, logits, variables.pose.camera(), gradient);
    if (gradient && value.finite) {
      copy_to_gradient(value.shape_gradient, variables.shape);
      copy_to_gradient(value.texture_gradient, variables.texture);
      variables.pose.set_gradient(value.camera_gradient);
    }
    return Evaluation{value.terms, value.finite};
  };

  const Stopwatch phase;
  const Evaluation initial = problem.evaluate(false);
  if (!initial.finite) throw Error("the objective is not finite at the template and camera");
  result.initial_losses = initial.terms;
  result.initial_vertices = objective_.vertices();
  StagedOptimisation optimisation(std::move(problem));
  result.stages = optimisation.run(options_.iterations, progress, result.warnings);
  result.timings.optimisation = phase.wall();
  result.cpu_timings.optimisation = phase.cpu();

  // The final state (the last iterate, as the inversion returns), rendered.
  result.final_losses = optimisation.final_losses(result.warnings);
  record_final_state(objective_, variables.pose.camera(), options_, result);
}

}  // namespace meshinv::inversion
