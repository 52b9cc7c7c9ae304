#include "core/inversion/chamfer_terms.h"

#include "geometry/error.h"

namespace meshinv::inversion {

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

void ChamferTerms::add_pixel_term(const render::RenderResult& rendered, LossTerms& terms,
                                  Image* image_gradient) {
  const loss::LossTerm& term = options_.losses.chamfer_texture_pixel;
  if (!term.enabled) return;
  if (!pixel_loss_) throw Error("inversion objective: no target photo set");
  const loss::ChamferTextureValue& pixel =
      pixel_loss_->evaluate(rendered.image, rendered.hard_mask, image_gradient);
  terms.chamfer_texture_pixel = pixel.value;
  terms.total += term.weight * pixel.value;
  if (image_gradient) {
    for (float& g : image_gradient->pixels) g *= float(term.weight);
  }
}

}  // namespace meshinv::inversion
