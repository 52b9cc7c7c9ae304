#include "core/inversion/shape_refinement.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/inversion/direct_fit.h"
#include "core/inversion/final_state.h"
#include "core/inversion/pose_variables.h"
#include "core/inversion/staged_optimisation.h"
#include "core/nn/adam.h"
#include "geometry/error.h"
#include "geometry/half_map.h"

namespace meshinv::inversion {
namespace {

// The refinement's progress phase (JobProgress weighs it).
constexpr const char* kRefinePhase = "refine";

// The objective's options: the inversion's mask and texture terms (the feature term too with VGG
// weights; without them it is off, and the latent stages have said so once), the refinement's
// smoothness, and no latent term (z is fixed).
InversionOptions refinement_objective_options(const InversionOptions& options) {
  InversionOptions refined = options;
  refined.losses.latent.enabled = false;
  if (options.vgg_weights.empty()) refined.losses.chamfer_texture_feature.enabled = false;
  refined.losses.smoothness.enabled = options.refinement.smoothness_weight > 0;
  refined.losses.smoothness.weight = options.refinement.smoothness_weight;
  const float pixels = float(options.image_size) / float(kInversionImageSize);
  refined.soft_silhouette_sharpness = options.refinement.silhouette_sharpness * pixels * pixels;
  if (options.refinement.silhouette_weight > 0) {
    refined.losses.iou_mask = {true, options.refinement.silhouette_weight};
  }
  return refined;
}

}  // namespace

double add_residual_term(const PlanarMap& residual, double weight, PlanarMap& gradient) {
  const double n = double(std::max<Eigen::Index>(residual.values.size(), 1));
  gradient.values += float(2 * weight / n) * residual.values;
  return residual.values.cast<double>().squaredNorm() / n;
}

RefinementObjective::RefinementObjective(const Mesh& template_mesh, int mesh_map_size,
                                         int texture_resolution, const InversionOptions& options)
    : options_(refinement_objective_options(options)),
      objective_(template_mesh, texture_resolution, options_, mesh_map_size) {}

const DirectObjectiveValue& RefinementObjective::evaluate(
    const PlanarMap& base, const PlanarMap& residual, const PlanarMap& texture,
    const WeakPerspectiveCamera<float>& camera, bool gradient) {
  if (!base.same_shape(residual)) throw Error("shape refinement: the residual's shape differs");
  half_map_ = base;
  half_map_.values += residual.values;
  value_ = objective_.evaluate_with_texture(half_map_, texture, camera, gradient);
  const double weight = options_.refinement.residual_weight;
  PlanarMap& shape_gradient = value_.shape_gradient;
  if (!gradient || !value_.finite)
    shape_gradient = PlanarMap(base.channels, base.height, base.width);
  value_.terms.residual = add_residual_term(residual, weight, shape_gradient);
  value_.terms.total += weight * value_.terms.residual;
  value_.finite = value_.finite && std::isfinite(value_.terms.total);
  return value_;
}

ShapeRefiner::ShapeRefiner(const Mesh& template_mesh, int mesh_map_size, int texture_resolution,
                           const InversionOptions& options)
    : objective_(template_mesh, mesh_map_size, texture_resolution, options),
      symmetry_(find_mirror_symmetry(objective_.direct().decoder().template_vertices())) {}

void ShapeRefiner::refine(InversionResult& result, const ProgressCallback& progress) {
  const InversionOptions& options = objective_.options();
  const RefinementOptions& settings = options.refinement;
  if (settings.iterations == 0) return;
  const Stopwatch start;
  objective_.set_target(result.input);
  const PlanarMap base = half_of_symmetric_map(result.mesh_map);
  nn::Parameter residual;
  residual.name = "residual";
  residual.resize({1, base.channels, base.height, base.width});
  residual.value.set_zero();
  PoseVariables pose;
  pose.set(result.camera);
  nn::AdamOptions residual_options;
  residual_options.beta1 = kDirectMapAdamBeta1;
  residual_options.beta2 = kDirectMapAdamBeta2;
  nn::Adam residual_adam({&residual}, residual_options);
  nn::Adam pose_adam(pose.parameters(), inversion_adam_options());

  StagedProblem problem;
  problem.variables = pose.parameters();
  problem.variables.insert(problem.variables.begin(), &residual);
  problem.adams = {{&residual_adam, {settings.learning_rate}},
                   {&pose_adam,
                    {settings.pose_learning_rate},
                    &StageLog::pose_learning_rate,
                    result.camera_fine_tuned}};
  problem.phase = kRefinePhase;
  PlanarMap offset(base.channels, base.height, base.width);
  problem.evaluate = [&](bool gradient) {
    std::copy_n(residual.value.data(), offset.values.size(), offset.values.data());
    const DirectObjectiveValue& value =
        objective_.evaluate(base, offset, result.texture, pose.camera(), gradient);
    if (gradient && value.finite) {
      std::copy_n(value.shape_gradient.values.data(), value.shape_gradient.values.size(),
                  residual.gradient.data());
      pose.set_gradient(value.camera_gradient);
    }
    return Evaluation{value.terms, value.finite};
  };
  if (!problem.evaluate(false).finite) {
    result.warnings.push_back(
        "the shape refinement was skipped: its objective is not finite at the inverted shape");
    return;
  }
  RefinementRecord record;
  record.iterations = settings.iterations;
  record.mask_iou_before = result.mask_iou;
  record.losses_before = result.final_losses;
  record.vertices_before =
      result.unfolded_mirror_pairs > 0 ? result.unfolded_vertices_before : result.vertices;

  StagedOptimisation optimisation(std::move(problem));
  std::vector<StageLog> logs = optimisation.run({settings.iterations}, progress, result.warnings);
  result.stages.insert(result.stages.end(), logs.begin(), logs.end());
  result.final_losses = optimisation.final_losses(result.warnings);
  record_final_state(objective_.direct(), pose.camera(), options, result, &symmetry_);
  result.refinement = std::move(record);
  result.timings.refinement = start.wall();
  result.cpu_timings.refinement = start.cpu();
}

}  // namespace meshinv::inversion
