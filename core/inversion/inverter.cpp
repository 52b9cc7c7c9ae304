#include "core/inversion/inverter.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/inversion/final_state.h"
#include "core/prior/class_rule.h"
#include "core/prior/latent_sampling.h"
#include "geometry/error.h"
#include "geometry/template_sphere.h"

namespace meshinv::inversion {
namespace {

nn::AdamOptions adam_options() {
  nn::AdamOptions options;
  options.beta1 = kAdamBeta1;
  options.beta2 = kAdamBeta2;
  return options;
}

}  // namespace

// The optimised variables at a point whose objective was finite, to go back to (§ issue: NaN
// during optimisation restores the last finite state).
struct FiniteState {
  Eigen::VectorXf z, scale, translation, quaternion;
};

Inverter::Inverter(std::unique_ptr<prior::Generator> generator, const InversionOptions& options)
    : options_(options),
      generator_(std::move(generator)),
      template_(make_template_sphere(generator_->config().template_rings)),
      objective_(*generator_, template_, options_) {
  generator_->set_training(false);  // eval mode: BN running statistics (method-reference §6)
  z_.name = "z";
  z_.resize({1, generator_->config().latent_dim, 1, 1});
  scale_.name = "scale";
  scale_.resize({1, 1, 1, 1});
  translation_.name = "translation";
  translation_.resize({1, 3, 1, 1});
  quaternion_.name = "rotation";
  quaternion_.resize({1, 4, 1, 1});
}

WeakPerspectiveCamera<float> Inverter::pose() const {
  WeakPerspectiveCamera<float> camera;
  camera.scale = scale_.value.data()[0];
  camera.tx = translation_.value.data()[0];
  camera.ty = translation_.value.data()[1];
  camera.quaternion = Eigen::Map<const Eigen::Vector4f>(quaternion_.value.data());
  return camera;
}

void Inverter::set_pose(const WeakPerspectiveCamera<float>& camera) {
  scale_.value.data()[0] = camera.scale;
  translation_.value.data()[0] = camera.tx;
  translation_.value.data()[1] = camera.ty;
  translation_.value.data()[2] = 0;
  Eigen::Map<Eigen::Vector4f>(quaternion_.value.data()) = camera.quaternion;
}

InversionResult Inverter::invert(const PreparedPhoto& photo,
                                 std::optional<std::int64_t> class_index,
                                 const std::optional<WeakPerspectiveCamera<float>>& camera,
                                 const ProgressCallback& progress) {
  const Stopwatch start;
  const prior::GeneratorConfig& config = generator_->config();
  class_index = prior::resolve_class(config.class_count, class_index, "the class");
  std::vector<std::int64_t> classes;
  if (class_index) classes.push_back(*class_index);
  if (camera && !camera->to_vector().allFinite()) throw Error("the given camera is not finite");

  InversionResult result;
  result.class_index = class_index.value_or(-1);
  result.input = photo;
  objective_.set_target(result.input);
  objective_.profile().reset();
  result.timings.prepare = start.wall();
  result.cpu_timings.prepare = start.cpu();

  // Camera: given, or searched on the mean shape.
  Stopwatch phase;
  const int dim = config.latent_dim;
  nn::Tensor z(1, dim);
  if (camera) {
    result.initial_camera = *camera;
  } else {
    if (progress) progress({"camera", 0, 1, 0});
    z.set_zero();
    const MatrixX3fR mean_shape = objective_.shape_of(z, classes);
    result.camera_estimate = estimate_camera(mean_shape, objective_.mask_loss(),
                                             options_.camera_search, options_.quaternion_mode);
    result.initial_camera = result.camera_estimate->camera;
    if (progress) progress({"camera", 1, 1, result.camera_estimate->refined_loss});
  }
  result.timings.camera = phase.wall();
  result.cpu_timings.camera = phase.cpu();

  phase = Stopwatch();
  choose_initial_latent(classes, result.initial_camera, progress, z, result);
  result.timings.initialisation = phase.wall();
  result.cpu_timings.initialisation = phase.cpu();

  // Optimisation: two Adams, fresh per photo unless the reference's carry-over is asked for.
  phase = Stopwatch();
  z_.value.flat() = z.flat();
  set_pose(result.initial_camera);
  if (!options_.carry_optimizer_state || !latent_adam_) {
    latent_adam_.emplace(std::vector<nn::Parameter*>{&z_}, adam_options());
    pose_adam_.emplace(std::vector<nn::Parameter*>{&scale_, &translation_, &quaternion_},
                       adam_options());
  }
  const ObjectiveValue& initial = objective_.evaluate(z_.value, classes, pose(), false);
  if (!initial.finite) throw Error("the objective is not finite at the initial z and camera");
  result.initial_losses = initial.terms;
  result.initial_vertices = objective_.vertices();
  FiniteState last_finite{z_.value.flat(), scale_.value.flat(), translation_.value.flat(),
                          quaternion_.value.flat()};
  for (size_t stage = 0; stage < options_.iterations.size(); ++stage) {
    const Stopwatch stage_start;
    StageLog log;
    log.latent_learning_rate = options_.latent_learning_rates[stage];
    log.pose_learning_rate = options_.pose_learning_rates[stage];
    latent_adam_->options.learning_rate = log.latent_learning_rate;
    pose_adam_->options.learning_rate = log.pose_learning_rate;
    const int iterations = options_.iterations[stage];
    const std::string name = "stage " + std::to_string(stage + 1);
    for (int i = 0; i < iterations; ++i) {
      const ObjectiveValue& value = objective_.evaluate(z_.value, classes, pose(), true);
      if (!value.finite) {
        z_.value.flat() = last_finite.z;
        scale_.value.flat() = last_finite.scale;
        translation_.value.flat() = last_finite.translation;
        quaternion_.value.flat() = last_finite.quaternion;
        log.warning = name + " stopped at iteration " + std::to_string(i + 1) +
                      ": the objective or its gradient is not finite; the last finite state "
                      "was restored";
        result.warnings.push_back(log.warning);
        break;
      }
      last_finite = {z_.value.flat(), scale_.value.flat(), translation_.value.flat(),
                     quaternion_.value.flat()};
      log.losses.push_back(value.terms);
      z_.gradient.flat() = value.z_gradient;
      scale_.gradient.data()[0] = value.camera_gradient[0];
      translation_.gradient.data()[0] = value.camera_gradient[1];
      translation_.gradient.data()[1] = value.camera_gradient[2];
      translation_.gradient.data()[2] = 0;  // the translation's z has no effect (§3)
      quaternion_.gradient.flat() = value.camera_gradient.tail<4>();
      latent_adam_->step();
      if (options_.fine_tune_camera) pose_adam_->step();
      if (progress) progress({name, i + 1, iterations, value.terms.total});
    }
    log.seconds = stage_start.wall();
    log.cpu_seconds = stage_start.cpu();
    result.stages.push_back(std::move(log));
  }
  result.timings.optimisation = phase.wall();
  result.cpu_timings.optimisation = phase.cpu();

  // The final state, rendered (the reference returns the last iterate).
  const ObjectiveValue& final_value = objective_.evaluate(z_.value, classes, pose(), false);
  if (!final_value.finite) {
    z_.value.flat() = last_finite.z;
    scale_.value.flat() = last_finite.scale;
    translation_.value.flat() = last_finite.translation;
    quaternion_.value.flat() = last_finite.quaternion;
    result.warnings.push_back("the final state is not finite; the last finite state was restored");
    objective_.evaluate(z_.value, classes, pose(), false);
  }
  result.final_losses = objective_.evaluate(z_.value, classes, pose(), false).terms;
  result.z = z_.value;
  record_final_state(objective_, pose(), options_, result);
  result.timings.total = start.wall();
  result.cpu_timings.total = start.cpu();
  return result;
}

void Inverter::choose_initial_latent(const std::vector<std::int64_t>& classes,
                                     const WeakPerspectiveCamera<float>& camera,
                                     const ProgressCallback& progress, nn::Tensor& z,
                                     InversionResult& result) {
  const int dim = generator_->config().latent_dim, count = options_.init_samples;
  z.set_zero();
  result.init_samples = count;
  if (count == 0) return;
  const nn::Tensor candidates = prior::sample_latent(count, dim, options_.seed, std::nullopt);
  nn::Tensor candidate(1, dim);
  const auto load = [&](int k) {
    candidate.flat() = Eigen::Map<const Eigen::VectorXf>(candidates.sample(k), dim);
  };
  const bool screening = options_.init_finalists > 0 && options_.init_finalists < count;
  const int finalists = screening ? options_.init_finalists : count;
  const int steps = screening ? count + finalists : count;
  std::vector<int> order(static_cast<size_t>(count));
  std::iota(order.begin(), order.end(), 0);
  if (screening) {
    const Stopwatch start;
    // Non-finite scores sort last; ties keep the draw order (a deterministic choice).
    std::vector<double> score(static_cast<size_t>(count));
    for (int k = 0; k < count; ++k) {
      load(k);
      const double total = objective_.evaluate_shape(candidate, classes, camera).total;
      score[size_t(k)] = std::isfinite(total) ? total : std::numeric_limits<double>::infinity();
      if (progress) progress({"init", k + 1, steps, score[size_t(k)]});
    }
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return score[size_t(a)] < score[size_t(b)]; });
    order.resize(size_t(finalists));
    result.timings.screening = start.wall();
    result.cpu_timings.screening = start.cpu();
  }
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < finalists; ++i) {
    load(order[size_t(i)]);
    const ObjectiveValue& value = objective_.evaluate(candidate, classes, camera, false);
    if (value.finite && value.terms.total < best) {
      best = value.terms.total;
      z.flat() = candidate.flat();
    }
    if (progress) progress({"init", steps - finalists + i + 1, steps, best});
  }
  result.init_finalists = finalists;
}

double mask_iou(const Image& input_mask, const Image& predicted_mask) {
  if (input_mask.width != predicted_mask.width || input_mask.height != predicted_mask.height) {
    throw Error("mask IoU: the masks differ in size");
  }
  double intersection = 0, union_ = 0;
  for (int y = 0; y < input_mask.height; ++y) {
    for (int x = 0; x < input_mask.width; ++x) {
      const double a = input_mask.at(x, y, 0), b = predicted_mask.at(x, y, 0);
      intersection += a * b;
      union_ += a + b - a * b;
    }
  }
  return union_ > 0 ? intersection / union_ : 0.0;
}

}  // namespace meshinv::inversion
