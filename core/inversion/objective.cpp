#include "core/inversion/objective.h"

#include <cmath>

#include "core/loss/latent.h"
#include "core/loss/silhouette_baselines.h"
#include "core/loss/texture_l1.h"
#include "geometry/error.h"

namespace meshinv::inversion {
namespace {

bool uses_soft_silhouette(const loss::LossOptions& losses) {
  return losses.iou_mask.enabled || losses.l1_mask.enabled;
}

render::RenderSettings inversion_render_settings(const InversionOptions& options) {
  render::RenderSettings settings;
  settings.width = settings.height = options.image_size;
  // The reference's terms do not use the soft silhouette (the mask term compares vertices); its
  // pass costs more than the hard one, so it runs only for a silhouette term.
  settings.soft_silhouette = uses_soft_silhouette(options.losses);
  settings.soft_sharpness = options.soft_silhouette_sharpness;
  settings.threads = options.threads;
  return settings;
}

// to += weight · from, for image gradients of the same size.
void add_scaled(Image& to, double weight, const Image& from) {
  for (size_t i = 0; i < to.pixels.size(); ++i) to.pixels[i] += float(weight) * from.pixels[i];
}

void copy_map(const nn::Tensor& tensor, PlanarMap& map) {
  if (map.channels != tensor.c() || map.height != tensor.h() || map.width != tensor.w()) {
    map = PlanarMap(tensor.c(), tensor.h(), tensor.w());
  }
  map.values = Eigen::Map<const Eigen::VectorXf>(tensor.data(), map.values.size());
}

void copy_map(const PlanarMap& map, nn::Tensor& tensor) {
  tensor.resize(1, map.channels, map.height, map.width);
  tensor.flat() = map.values;
}

}  // namespace

InversionObjective::InversionObjective(prior::Generator& generator, const Mesh& template_mesh,
                                       const InversionOptions& options)
    : generator_(generator),
      options_(options),
      mesh_(extract_mesh_arrays(template_mesh)),
      decoder_(template_mesh, generator.config().mesh_resolution,
               generator.config().mesh_resolution),
      renderer_(inversion_render_settings(options)),
      chamfer_(options),
      silhouette_terms_(uses_soft_silhouette(options.losses)),
      placeholder_texture_(3, 2, 2) {
  validate(options_);
  if (options_.losses.smoothness.enabled) smoothness_.emplace(template_mesh);
}

void InversionObjective::set_target(const PreparedPhoto& photo) {
  target_mask_ = photo.mask;
  chamfer_.set_target(photo);
}

void InversionObjective::add_silhouette_terms(LossTerms& terms, bool gradient) {
  const loss::LossOptions& weights = options_.losses;
  const Image& soft = renderer_.result().soft_mask;
  if (gradient) soft_gradient_ = Image(soft.width, soft.height, 1);
  const auto add = [&](const loss::LossTerm& term, const loss::ImageLossValue& value,
                       double& slot) {
    slot = value.value;
    terms.total += term.weight * value.value;
    if (gradient) add_scaled(soft_gradient_, term.weight, value.gradient);
  };
  if (weights.iou_mask.enabled) {
    add(weights.iou_mask, loss::iou_mask_loss(soft, target_mask_), terms.iou_mask);
  }
  if (weights.l1_mask.enabled) {
    add(weights.l1_mask, loss::l1_mask_loss(soft, target_mask_), terms.l1_mask);
  }
}

loss::ChamferMask& InversionObjective::mask_loss() { return chamfer_.mask_loss(); }

void InversionObjective::run_generator(const nn::Tensor& z,
                                       const std::vector<std::int64_t>& classes) {
  const prior::GeneratorOutput& out = generator_.forward(z, classes);
  profile_.lap(ObjectivePhase::generator_forward);
  copy_map(out.texture, texture_);
  copy_map(out.mesh_map, mesh_map_);
  vertices_ = decoder_.vertices(mesh_map_);
}

std::vector<LossTerms> InversionObjective::evaluate_shapes(
    const nn::Tensor& z, const std::vector<std::int64_t>& classes,
    const WeakPerspectiveCamera<float>& camera) {
  if (!chamfer_.has_target()) throw Error("inversion objective: no target photo set");
  const nn::Tensor& maps = generator_.forward_mesh(z, classes);
  if (mesh_map_.channels != maps.c() || mesh_map_.height != maps.h() ||
      mesh_map_.width != maps.w()) {
    mesh_map_ = PlanarMap(maps.c(), maps.h(), maps.w());
  }
  std::vector<LossTerms> terms;
  terms.reserve(size_t(z.n()));
  for (int k = 0; k < z.n(); ++k) {
    mesh_map_.values = Eigen::Map<const Eigen::VectorXf>(maps.sample(k), maps.sample_size());
    terms.push_back(
        shape_terms(Eigen::Map<const Eigen::VectorXf>(z.sample(k), z.sample_size()), camera));
  }
  return terms;
}

LossTerms InversionObjective::shape_terms(const Eigen::VectorXf& code,
                                          const WeakPerspectiveCamera<float>& camera) {
  const loss::LossOptions& weights = options_.losses;
  vertices_ = decoder_.vertices(mesh_map_);
  ndc_ = project(camera, vertices_, options_.quaternion_mode);
  LossTerms terms;
  if (!ndc_.allFinite()) {
    terms.total = std::nan("");
    return terms;
  }
  chamfer_.add_mask_term(ndc_, terms, nullptr);
  if (silhouette_terms_) {
    renderer_.render(ndc_, mesh_, placeholder_texture_);
    add_silhouette_terms(terms, false);
  }
  if (weights.latent.enabled) {
    terms.latent = loss::latent_loss(code).value;
    terms.total += weights.latent.weight * terms.latent;
  }
  if (smoothness_) {
    terms.smoothness = smoothness_->evaluate(vertices_).value;
    terms.total += weights.smoothness.weight * terms.smoothness;
  }
  return terms;
}

MatrixX3fR InversionObjective::shape_of(const nn::Tensor& z,
                                        const std::vector<std::int64_t>& classes) {
  copy_map(generator_.forward_mesh(z, classes), mesh_map_);
  vertices_ = decoder_.vertices(mesh_map_);
  return vertices_;
}

const render::RenderResult& InversionObjective::render(const MatrixX3fR& vertices,
                                                       const PlanarMap& texture,
                                                       const WeakPerspectiveCamera<float>& camera) {
  ndc_ = project(camera, vertices, options_.quaternion_mode);
  return renderer_.render(ndc_, mesh_, texture);
}

const ObjectiveValue& InversionObjective::evaluate(const nn::Tensor& z,
                                                   const std::vector<std::int64_t>& classes,
                                                   const WeakPerspectiveCamera<float>& camera,
                                                   bool gradient) {
  if (!chamfer_.has_target()) throw Error("inversion objective: no target photo set");
  const loss::LossOptions& weights = options_.losses;
  value_ = ObjectiveValue();
  profile_.start(gradient);
  run_generator(z, classes);
  ndc_ = project(camera, vertices_, options_.quaternion_mode);
  profile_.lap(ObjectivePhase::decode_and_project);
  if (!ndc_.allFinite()) {
    value_.finite = false;
    value_.terms.total = std::nan("");
    return value_;
  }
  LossTerms& terms = value_.terms;
  ndc_gradient_ = MatrixX3fR::Zero(ndc_.rows(), 3);
  chamfer_.add_mask_term(ndc_, terms, gradient ? &ndc_gradient_ : nullptr);
  profile_.lap(ObjectivePhase::mask_loss);
  const bool image_terms = chamfer_.texture_terms() || weights.l1_texture.enabled;
  const bool rendered = image_terms || silhouette_terms_;
  if (rendered) {
    const render::RenderResult& r = renderer_.render(ndc_, mesh_, texture_);
    profile_.lap(ObjectivePhase::render);
    if (gradient) image_gradient_ = Image(r.image.width, r.image.height, r.image.channels);
    chamfer_.add_texture_terms(r, terms, gradient ? &image_gradient_ : nullptr);
    if (weights.l1_texture.enabled) {
      const loss::ImageLossValue l1 =
          loss::l1_texture_loss(r.image, chamfer_.signed_target(), target_mask_);
      terms.l1_texture = l1.value;
      terms.total += weights.l1_texture.weight * l1.value;
      if (gradient) add_scaled(image_gradient_, weights.l1_texture.weight, l1.gradient);
    }
    if (silhouette_terms_) add_silhouette_terms(terms, gradient);
  }
  const Eigen::Map<const Eigen::VectorXf> code(z.data(), z.size());
  const loss::LatentValue latent = loss::latent_loss(code);
  if (weights.latent.enabled) {
    terms.latent = latent.value;
    terms.total += weights.latent.weight * latent.value;
  }
  loss::SmoothnessValue flat;
  if (smoothness_) {
    flat = smoothness_->evaluate(vertices_);
    terms.smoothness = flat.value;
    terms.total += weights.smoothness.weight * flat.value;
  }
  profile_.lap(ObjectivePhase::image_losses);
  value_.finite = std::isfinite(terms.total);
  if (!gradient || !value_.finite) return value_;

  // Backward: image → (NDC, texture), NDC → (vertices, camera), vertices → mesh map → z.
  texture_gradient_.resize(0, 0, 0, 0);
  if (rendered) {
    const render::RenderGradient& rg =
        renderer_.backward(image_gradient_, silhouette_terms_ ? &soft_gradient_ : nullptr);
    ndc_gradient_ += rg.ndc;
    profile_.lap(ObjectivePhase::render_backward);
    // Without an image term the texture gradient is zero: the generator skips its texture branch.
    if (image_terms) copy_map(rg.texture, texture_gradient_);
  }
  ndc_gradient_.col(2).setZero();  // depth gets no gradient (method-reference §4)
  ProjectionGradient<float> pg =
      project_backward(camera, vertices_, ndc_gradient_, options_.quaternion_mode);
  if (smoothness_) pg.vertices += float(weights.smoothness.weight) * flat.gradient;
  copy_map(decoder_.vertices_adjoint(pg.vertices), mesh_gradient_);
  profile_.lap(ObjectivePhase::geometry_backward);
  generator_.backward(texture_gradient_, mesh_gradient_, &z_gradient_, false);
  profile_.lap(ObjectivePhase::generator_backward);
  value_.z_gradient = z_gradient_.flat();
  if (weights.latent.enabled) value_.z_gradient += float(weights.latent.weight) * latent.gradient;
  value_.camera_gradient = pg.camera;
  value_.finite = value_.z_gradient.allFinite() && value_.camera_gradient.allFinite();
  return value_;
}

}  // namespace meshinv::inversion
