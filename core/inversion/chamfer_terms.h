#pragma once
// The reference's two Chamfer terms of the inversion objective (method-reference §5.1, §5.2), as
// InversionObjective and DirectObjective both add them: 10·L_mask on the projected vertices and
// 1·L_pix on the render, each weighted and accumulated into LossTerms, their gradients scaled by
// the same weights. Holds the two losses (their target points and random stream) for one photo.
#include <optional>

#include "core/inversion/inversion_options.h"
#include "core/inversion/loss_terms.h"
#include "core/inversion/prepare_photo.h"
#include "core/loss/chamfer_mask.h"
#include "core/loss/chamfer_texture_pixel.h"
#include "core/render/renderer.h"

namespace meshinv::inversion {

class ChamferTerms {
 public:
  // `options`: the weights, the texture settings and seed, the thread count; kept by copy.
  explicit ChamferTerms(const InversionOptions& options) : options_(options) {}
  // The photo (pre-processed, options' image_size square; meshinv::Error otherwise): keeps its
  // signed image I_t = 2·img − 1 (method-reference §5), builds both losses' target points and
  // restarts the subsampling stream from the options' seed.
  void set_target(const PreparedPhoto& photo);
  bool has_target() const { return mask_loss_.has_value(); }
  const Image& signed_target() const { return signed_target_; }  // H × W × 3, of set_target()

  // Adds weight·L_mask of the vertices' NDC positions `ndc` (#V by 3) to `terms` (when the term
  // is on); with `ndc_gradient` (#V by 3), adds weight · d L_mask / d ndc to it.
  void add_mask_term(const MatrixX3fR& ndc, LossTerms& terms, MatrixX3fR* ndc_gradient);
  // Adds weight·L_pix of `rendered` (its image and hard mask) to `terms` (when the term is on);
  // with `image_gradient`, sets it to weight · d L_pix / d rendered image (H × W × 3).
  void add_pixel_term(const render::RenderResult& rendered, LossTerms& terms,
                      Image* image_gradient);

  // Throws meshinv::Error before set_target().
  loss::ChamferMask& mask_loss();

 private:
  InversionOptions options_;
  Image signed_target_;
  std::optional<loss::ChamferMask> mask_loss_;
  std::optional<loss::ChamferTexturePixel> pixel_loss_;
};

}  // namespace meshinv::inversion
