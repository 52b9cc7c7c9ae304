#include "core/inversion/direct_fit.h"

#include <algorithm>
#include <cmath>

#include "core/inversion/final_state.h"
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

nn::AdamOptions pose_adam_options() {
  nn::AdamOptions options;
  options.beta1 = kAdamBeta1;  // the inversion's pose betas (method-reference §6)
  options.beta2 = kAdamBeta2;
  return options;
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

  // The variables: zero displacement, a uniform texture, the camera as the inversion holds it.
  const int size = kDirectMeshMapSize, texture_size = direct_.texture_resolution;
  nn::Parameter shape, texture, scale, translation, quaternion;
  shape.resize({1, 3, size, size / 2});
  shape.value.set_zero();
  texture.resize({1, 3, texture_size, texture_size / 2});
  const Eigen::Vector3f colour = start_colour(direct_.texture_start, result.input);
  const Eigen::Index plane = Eigen::Index(texture_size) * (texture_size / 2);
  for (int c = 0; c < 3; ++c) {
    texture.value.flat().segment(c * plane, plane).setConstant(std::atanh(colour[c]));
  }
  scale.resize({1, 1, 1, 1});
  translation.resize({1, 3, 1, 1});
  quaternion.resize({1, 4, 1, 1});
  const auto set_pose = [&](const WeakPerspectiveCamera<float>& c) {
    scale.value.data()[0] = c.scale;
    translation.value.data()[0] = c.tx;
    translation.value.data()[1] = c.ty;
    translation.value.data()[2] = 0;
    Eigen::Map<Eigen::Vector4f>(quaternion.value.data()) = c.quaternion;
  };
  const auto pose = [&] {
    WeakPerspectiveCamera<float> c;
    c.scale = scale.value.data()[0];
    c.tx = translation.value.data()[0];
    c.ty = translation.value.data()[1];
    c.quaternion = Eigen::Map<const Eigen::Vector4f>(quaternion.value.data());
    return c;
  };
  set_pose(result.initial_camera);
  nn::AdamOptions map_options;
  map_options.beta1 = kDirectMapAdamBeta1;
  map_options.beta2 = kDirectMapAdamBeta2;
  nn::Adam shape_adam({&shape}, map_options), texture_adam({&texture}, map_options);
  nn::Adam pose_adam({&scale, &translation, &quaternion}, pose_adam_options());

  PlanarMap half_map(3, size, size / 2), logits(3, texture_size, texture_size / 2);
  const auto evaluate = [&](bool gradient) -> const DirectObjectiveValue& {
    copy_to_map(shape, half_map);
    copy_to_map(texture, logits);
    return objective_.evaluate(half_map, logits, pose(), gradient);
  };
  struct State {
    Eigen::VectorXf shape, texture, scale, translation, quaternion;
  };
  const auto save = [&] {
    return State{shape.value.flat(), texture.value.flat(), scale.value.flat(),
                 translation.value.flat(), quaternion.value.flat()};
  };
  const auto restore = [&](const State& s) {
    shape.value.flat() = s.shape;
    texture.value.flat() = s.texture;
    scale.value.flat() = s.scale;
    translation.value.flat() = s.translation;
    quaternion.value.flat() = s.quaternion;
  };

  phase = Stopwatch();
  const DirectObjectiveValue& initial = evaluate(false);
  if (!initial.finite) throw Error("the objective is not finite at the template and camera");
  result.initial_losses = initial.terms;
  result.initial_vertices = objective_.vertices();
  State last_finite = save();
  for (size_t stage = 0; stage < options_.iterations.size(); ++stage) {
    const Stopwatch stage_start;
    StageLog log;
    log.pose_learning_rate = options_.pose_learning_rates[stage];
    shape_adam.options.learning_rate = direct_.shape_learning_rates[stage];
    texture_adam.options.learning_rate = direct_.texture_learning_rates[stage];
    pose_adam.options.learning_rate = log.pose_learning_rate;
    const int iterations = options_.iterations[stage];
    const std::string name = "stage " + std::to_string(stage + 1);
    for (int i = 0; i < iterations; ++i) {
      const DirectObjectiveValue& value = evaluate(true);
      if (!value.finite) {
        restore(last_finite);
        log.warning = name + " stopped at iteration " + std::to_string(i + 1) +
                      ": the objective or its gradient is not finite; the last finite state "
                      "was restored";
        result.warnings.push_back(log.warning);
        break;
      }
      last_finite = save();
      log.losses.push_back(value.terms);
      copy_to_gradient(value.shape_gradient, shape);
      copy_to_gradient(value.texture_gradient, texture);
      scale.gradient.data()[0] = value.camera_gradient[0];
      translation.gradient.data()[0] = value.camera_gradient[1];
      translation.gradient.data()[1] = value.camera_gradient[2];
      translation.gradient.data()[2] = 0;  // the translation's z has no effect (§3)
      quaternion.gradient.flat() = value.camera_gradient.tail<4>();
      shape_adam.step();
      texture_adam.step();
      pose_adam.step();
      if (progress) progress({name, i + 1, iterations, value.terms.total});
    }
    log.seconds = stage_start.wall();
    log.cpu_seconds = stage_start.cpu();
    result.stages.push_back(std::move(log));
  }
  result.timings.optimisation = phase.wall();
  result.cpu_timings.optimisation = phase.cpu();

  // The final state (the last iterate, as the inversion returns), rendered.
  if (!evaluate(false).finite) {
    restore(last_finite);
    result.warnings.push_back("the final state is not finite; the last finite state was restored");
  }
  result.final_losses = evaluate(false).terms;
  record_final_state(objective_, pose(), options_, result);
  result.timings.total = start.wall();
  result.cpu_timings.total = start.cpu();
  return result;
}

}  // namespace meshinv::inversion
