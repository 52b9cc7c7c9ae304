#include "core/inversion/chamfer_terms.h"

#include "geometry/error.h"

namespace meshinv::inversion {
namespace {

// to += weight · from, for image gradients of the same size.
void add_scaled(Image& to, double weight, const Image& from) {
  for (size_t i = 0; i < to.pixels.size(); ++i) to.pixels[i] += float(weight) * from.pixels[i];
}

double weight_of(const loss::LossTerm& term) { return term.enabled ? term.weight : 0.0; }

}  // namespace

ChamferTerms::ChamferTerms(const InversionOptions& options) : options_(options) {
  if (options_.losses.chamfer_texture_feature.enabled && !options_.vgg_weights.empty()) {
    vgg_.emplace(options_.vgg_weights);
  }
}

void ChamferTerms::set_target(const PreparedPhoto& photo) {
  if (photo.image.width != options_.image_size || photo.image.height != options_.image_size) {
    throw Error("the prepared photo is " + std::to_string(photo.image.width) + "x" +
                std::to_string(photo.image.height) + ", the objective renders at " +
                std::to_string(options_.image_size));
  }
  signed_target_ = photo.image;
  for (float& v : signed_target_.pixels) v = 2 * v - 1;
  mask_loss_.emplace(photo.mask, options_.threads);
  loss::ChamferTextureSettings settings = options_.losses.chamfer_texture;
  settings.threads = options_.threads;
  pixel_loss_.emplace(signed_target_, photo.mask, settings, options_.losses.seed);
  if (vgg_) {
    // The reference draws both levels' subsets from one stream; ours are two streams of the same
    // seed (at 64² cells the feature level keeps every point anyway, §5.3).
    feature_loss_.emplace(vgg_->forward(signed_target_, photo.mask), photo.mask, settings,
                          options_.losses.seed);
  }
}

bool ChamferTerms::texture_terms() const {
  const loss::LossOptions& l = options_.losses;
  return l.chamfer_texture_pixel.enabled || feature_term();
}

loss::ChamferMask& ChamferTerms::mask_loss() {
  if (!mask_loss_) throw Error("inversion objective: no target photo set");
  return *mask_loss_;
}

void ChamferTerms::add_mask_term(const MatrixX3fR& ndc, LossTerms& terms,
                                 MatrixX3fR* ndc_gradient) {
  const loss::LossTerm& term = options_.losses.chamfer_mask;
  if (!term.enabled) return;
  const loss::ChamferMaskValue& mask = mask_loss().evaluate(ndc);
  terms.chamfer_mask = mask.value;
  terms.total += term.weight * mask.value;
  if (ndc_gradient) *ndc_gradient += float(term.weight) * mask.gradient;
}

void ChamferTerms::add_texture_terms(const render::RenderResult& rendered, LossTerms& terms,
                                     Image* image_gradient) {
  if (!pixel_loss_) throw Error("inversion objective: no target photo set");
  add_pixel_term(rendered, terms, image_gradient);
  if (feature_term()) add_feature_term(rendered, terms, image_gradient);
}

void ChamferTerms::add_pixel_term(const render::RenderResult& rendered, LossTerms& terms,
                                  Image* image_gradient) {
  const loss::LossOptions& l = options_.losses;
  // The reverse direction is part of the pixel term: off with it (e.g. the L1 ablation).
  if (!l.chamfer_texture_pixel.enabled) return;
  const loss::ChamferDirections directions{l.chamfer_texture_pixel.weight,
                                           weight_of(l.chamfer_texture_pixel_reverse)};
  // Both directions in one matching; the value and gradient come weighted.
  const loss::ChamferTextureValue& pixel = pixel_loss_->evaluate(
      rendered.image, rendered.hard_mask, image_gradient ? &term_gradient_ : nullptr, directions);
  terms.chamfer_texture_pixel = pixel.to_target;
  terms.chamfer_texture_pixel_reverse = pixel.to_prediction;  // 0 when off
  terms.total += pixel.value;
  if (image_gradient) add_scaled(*image_gradient, 1.0, term_gradient_);
}

void ChamferTerms::add_feature_term(const render::RenderResult& rendered, LossTerms& terms,
                                    Image* image_gradient) {
  // The rendered image under its hard mask through VGG, as the target (method-reference §5.3);
  // the gradient goes back through the Chamfer term, the sampling and VGG to the image.
  const PlanarMap& features = vgg_->forward(rendered.image, rendered.hard_mask);
  const loss::ChamferTextureValue& value = feature_loss_->evaluate(
      features, rendered.hard_mask, image_gradient ? &feature_gradient_ : nullptr);
  const double weight = options_.losses.chamfer_texture_feature.weight;
  terms.chamfer_texture_feature = value.value;
  terms.total += weight * value.value;
  if (image_gradient) add_scaled(*image_gradient, weight, vgg_->backward(feature_gradient_));
}

}  // namespace meshinv::inversion
