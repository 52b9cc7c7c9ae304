#include "core/inversion/inverter.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/inversion/final_state.h"
#include "core/inversion/shape_refinement.h"
#include "core/prior/class_rule.h"
#include "core/prior/latent_sampling.h"
#include "geometry/error.h"
#include "geometry/template_sphere.h"

namespace meshinv::inversion {

Inverter::Inverter(std::unique_ptr<prior::Generator> generator, const InversionOptions& options)
    : options_(options),
      generator_(std::move(generator)),
      template_(make_template_sphere(generator_->config().template_rings)),
      symmetry_(find_mirror_symmetry(extract_mesh_arrays(template_).vertices)),
      objective_(*generator_, template_, options_) {
  generator_->set_training(false);  // eval mode: BN running statistics (method-reference §6)
  generator_->set_precision(nn::resolve_precision(options_.precision));
  if (options_.refinement.iterations > 0) {
    const prior::GeneratorConfig& config = generator_->config();
    refiner_ = std::make_unique<ShapeRefiner>(template_, config.mesh_resolution,
                                              config.texture_resolution, options_);
  }
  z_.name = "z";
  z_.resize({1, generator_->config().latent_dim, 1, 1});
}

Inverter::~Inverter() = default;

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
  result.precision = generator_->precision();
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

  optimise(classes, z, progress, result);
  if (refiner_) refiner_->refine(result, progress);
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
      // One candidate per mesh-branch forward: batching them saves no measurable CPU and
      // changes the scores in the last bits (docs/performance.md, "Fewer products").
      const double total = objective_.evaluate_shapes(candidate, classes, camera)[0].total;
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

void Inverter::optimise(const std::vector<std::int64_t>& classes, const nn::Tensor& z,
                        const ProgressCallback& progress, InversionResult& result) {
  // Two Adams, fresh per photo unless the reference's carry-over is asked for.
  const Stopwatch phase;
  z_.value.flat() = z.flat();
  pose_.set(result.initial_camera);
  if (!options_.carry_optimizer_state || !latent_adam_) {
    latent_adam_.emplace(std::vector<nn::Parameter*>{&z_}, inversion_adam_options());
    pose_adam_.emplace(pose_.parameters(), inversion_adam_options());
  }
  const ObjectiveValue& initial = objective_.evaluate(z_.value, classes, pose_.camera(), false);
  if (!initial.finite) throw Error("the objective is not finite at the initial z and camera");
  result.initial_losses = initial.terms;
  result.initial_vertices = objective_.vertices();
  result.camera_fine_tuned =
      fine_tunes_camera(options_.camera_fine_tuning, !result.camera_estimate.has_value());
  StagedOptimisation optimisation(staged_problem(classes, result.camera_fine_tuned));
  result.stages = optimisation.run(options_.iterations, progress, result.warnings);
  result.timings.optimisation = phase.wall();
  result.cpu_timings.optimisation = phase.cpu();

  // The final state, rendered (the reference returns the last iterate).
  result.final_losses = optimisation.final_losses(result.warnings);
  result.z = z_.value;
  record_final_state(objective_, pose_.camera(), options_, result, &symmetry_);
}

StagedProblem Inverter::staged_problem(const std::vector<std::int64_t>& classes,
                                       bool fine_tune_camera) {
  StagedProblem problem;
  problem.variables = pose_.parameters();
  problem.variables.insert(problem.variables.begin(), &z_);
  problem.early_stop = options_.early_stop;
  problem.adams = {
      {&*latent_adam_, options_.latent_learning_rates, &StageLog::latent_learning_rate},
      {&*pose_adam_, options_.pose_learning_rates, &StageLog::pose_learning_rate,
       fine_tune_camera}};
  problem.evaluate = [this, &classes](bool gradient) {
    const ObjectiveValue& value = objective_.evaluate(z_.value, classes, pose_.camera(), gradient);
    if (gradient && value.finite) {
      z_.gradient.flat() = value.z_gradient;
      pose_.set_gradient(value.camera_gradient);
    }
    return Evaluation{value.terms, value.finite};
  };
  return problem;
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
