#include "core/inversion/direct_objective.h"

#include <cmath>
#include <string>

#include "core/loss/silhouette_baselines.h"
#include "geometry/error.h"
#include "geometry/half_map.h"

namespace meshinv::inversion {
namespace {

render::RenderSettings direct_render_settings(const InversionOptions& options) {
  render::RenderSettings settings;
  settings.width = settings.height = options.image_size;
  // Only the soft-IoU silhouette term uses the soft silhouette (the mask term compares
  // vertices), as in the inversion; its pass is not free.
  settings.soft_silhouette = options.losses.iou_mask.enabled;
  settings.soft_sharpness = options.soft_silhouette_sharpness;
  settings.threads = options.threads;
  return settings;
}

void check_map(const PlanarMap& map, int height, int width, const char* what) {
  if (map.channels != 3 || map.height != height || map.width != width) {
    throw Error(std::string("no-prior objective: the ") + what + " must be 3 x " +
                std::to_string(height) + " x " + std::to_string(width) + ", got " +
                std::to_string(map.channels) + " x " + std::to_string(map.height) + " x " +
                std::to_string(map.width));
  }
}

}  // namespace

PlanarMap texture_of_logits(const PlanarMap& logits) {
  PlanarMap squashed = logits;
  squashed.values = logits.values.array().tanh().matrix();
  return symmetrize_half_map(squashed);
}

DirectObjective::DirectObjective(const Mesh& template_mesh, int texture_resolution,
                                 const InversionOptions& options, int mesh_map_size)
    : options_(options),
      texture_resolution_(texture_resolution),
      mesh_(extract_mesh_arrays(template_mesh)),
      decoder_(template_mesh, mesh_map_size),
      renderer_(direct_render_settings(options)),
      chamfer_(options) {
  validate(options_);
  if (texture_resolution < 4 || texture_resolution % 4 != 0) {
    throw Error("no-prior texture size must be a positive multiple of 4, got " +
                std::to_string(texture_resolution));
  }
  if (options_.losses.smoothness.enabled) smoothness_.emplace(template_mesh);
}

void DirectObjective::set_target(const PreparedPhoto& photo) {
  target_mask_ = photo.mask;
  chamfer_.set_target(photo);
}

loss::ChamferMask& DirectObjective::mask_loss() { return chamfer_.mask_loss(); }

const render::RenderResult& DirectObjective::render(const MatrixX3fR& vertices,
                                                    const PlanarMap& texture,
                                                    const WeakPerspectiveCamera<float>& camera) {
  ndc_ = project(camera, vertices, options_.quaternion_mode);
  return renderer_.render(ndc_, mesh_, texture);
}

const DirectObjectiveValue& DirectObjective::evaluate(const PlanarMap& half_mesh_map,
                                                      const PlanarMap& texture_logits,
                                                      const WeakPerspectiveCamera<float>& camera,
                                                      bool gradient) {
  check_map(texture_logits, texture_resolution_, texture_resolution_ / 2, "texture logits");
  texture_ = texture_of_logits(texture_logits);
  return evaluate_shape_and_texture(half_mesh_map, &texture_logits, camera, gradient);
}

const DirectObjectiveValue& DirectObjective::evaluate_with_texture(
    const PlanarMap& half_mesh_map, const PlanarMap& texture,
    const WeakPerspectiveCamera<float>& camera, bool gradient) {
  check_map(texture, texture_resolution_, texture_resolution_, "texture");
  texture_ = texture;
  return evaluate_shape_and_texture(half_mesh_map, nullptr, camera, gradient);
}

const DirectObjectiveValue& DirectObjective::evaluate_shape_and_texture(
    const PlanarMap& half_mesh_map, const PlanarMap* texture_logits,
    const WeakPerspectiveCamera<float>& camera, bool gradient) {
  if (!chamfer_.has_target()) throw Error("no-prior objective: no target photo set");
  check_map(half_mesh_map, decoder_.size(), decoder_.size() / 2, "half mesh map");
  const loss::LossOptions& weights = options_.losses;
  value_ = DirectObjectiveValue();
  vertices_ = decoder_.vertices(half_mesh_map, &mesh_map_);
  ndc_ = project(camera, vertices_, options_.quaternion_mode);
  if (!ndc_.allFinite()) {
    value_.finite = false;
    value_.terms.total = std::nan("");
    return value_;
  }
  LossTerms& terms = value_.terms;
  ndc_gradient_ = MatrixX3fR::Zero(ndc_.rows(), 3);
  chamfer_.add_mask_term(ndc_, terms, gradient ? &ndc_gradient_ : nullptr);
  const bool texture_terms = chamfer_.texture_terms();
  const bool silhouette_term = weights.iou_mask.enabled;
  if (texture_terms || silhouette_term) {
    const render::RenderResult& r = renderer_.render(ndc_, mesh_, texture_);
    if (gradient) image_gradient_ = Image(r.image.width, r.image.height, r.image.channels);
    chamfer_.add_texture_terms(r, terms, gradient ? &image_gradient_ : nullptr);
    if (silhouette_term) {
      loss::ImageLossValue iou = loss::iou_mask_loss(r.soft_mask, target_mask_);
      terms.iou_mask = iou.value;
      terms.total += weights.iou_mask.weight * iou.value;
      for (float& g : iou.gradient.pixels) g *= float(weights.iou_mask.weight);
      soft_gradient_ = std::move(iou.gradient);
    }
  }
  loss::SmoothnessValue flat;
  if (smoothness_) {
    flat = smoothness_->evaluate(vertices_);
    terms.smoothness = flat.value;
    terms.total += weights.smoothness.weight * flat.value;
  }
  value_.finite = std::isfinite(terms.total);
  if (!gradient || !value_.finite) return value_;

  // Backward: image → (NDC, texture), NDC → (vertices, camera), vertices → half mesh map,
  // texture → half texture → logits.
  value_.texture_gradient = PlanarMap(3, texture_resolution_, texture_resolution_ / 2);
  if (texture_terms || silhouette_term) {
    const render::RenderGradient& rg =
        renderer_.backward(image_gradient_, silhouette_term ? &soft_gradient_ : nullptr);
    ndc_gradient_ += rg.ndc;
    if (texture_logits) {
      value_.texture_gradient = symmetrize_half_map_adjoint(rg.texture);
      // d tanh(x)/dx = 1 − tanh²(x)
      value_.texture_gradient.values.array() *= 1 - texture_logits->values.array().tanh().square();
    }
  }
  ndc_gradient_.col(2).setZero();  // depth gets no gradient (method-reference §4)
  ProjectionGradient<float> pg =
      project_backward(camera, vertices_, ndc_gradient_, options_.quaternion_mode);
  if (smoothness_) pg.vertices += float(weights.smoothness.weight) * flat.gradient;
  value_.shape_gradient = decoder_.vertices_adjoint(pg.vertices);
  value_.camera_gradient = pg.camera;
  value_.finite = value_.shape_gradient.values.allFinite() &&
                  value_.texture_gradient.values.allFinite() && value_.camera_gradient.allFinite();
  return value_;
}

}  // namespace meshinv::inversion
