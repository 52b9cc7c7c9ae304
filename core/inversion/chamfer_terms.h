#pragma once
// The reference's Chamfer terms of the inversion objective (method-reference §5.1–§5.3), as
// InversionObjective and DirectObjective both add them: 10·L_mask on the projected vertices, and on
// the render 1·L_pix (with our reverse direction, photo → render, when on) and 0.04·L_feat when
// VGG weights are given (InversionOptions::vgg_weights), each weighted and accumulated into
// LossTerms, their gradients scaled by the same weights. Holds the losses (their target points
// and random streams) for one photo, and the VGG feature extractor.
#include <optional>

#include "core/inversion/inversion_options.h"
#include "core/inversion/loss_terms.h"
#include "core/inversion/prepare_photo.h"
#include "core/loss/chamfer_mask.h"
#include "core/loss/chamfer_texture_feature.h"
#include "core/loss/chamfer_texture_pixel.h"
#include "core/loss/vgg_features.h"
#include "core/render/renderer.h"

namespace meshinv::inversion {

class ChamferTerms {
 public:
  // `options`: the weights, the texture settings and seed, the thread count, the VGG weights;
  // kept by copy. Reads the VGG weights when the feature term is on and a file is given: throws
  // meshinv::Error naming the file for a missing, truncated or wrong-architecture one.
  explicit ChamferTerms(const InversionOptions& options);
  // The photo (pre-processed, options' image_size square; meshinv::Error otherwise): keeps its
  // signed image I_t = 2·img − 1 (method-reference §5), builds the losses' target points (and the
  // target's VGG features) and restarts the subsampling streams from the options' seed.
  void set_target(const PreparedPhoto& photo);
  bool has_target() const { return mask_loss_.has_value(); }
  const Image& signed_target() const { return signed_target_; }  // H × W × 3, of set_target()
  // Whether a texture term (the pixel term, the feature term) is on: they need a render.
  bool texture_terms() const;
  bool feature_term() const { return vgg_.has_value(); }

  // Adds weight·L_mask of the vertices' NDC positions `ndc` (#V by 3) to `terms` (when the term
  // is on); with `ndc_gradient` (#V by 3), adds weight · d L_mask / d ndc to it.
  void add_mask_term(const MatrixX3fR& ndc, LossTerms& terms, MatrixX3fR* ndc_gradient);
  // Adds the weighted texture terms that are on (L_pix's directions, L_feat) of `rendered` (its
  // image and hard mask) to `terms`; with `image_gradient` (H × W × 3), adds their weighted
  // d / d rendered image to it.
  void add_texture_terms(const render::RenderResult& rendered, LossTerms& terms,
                         Image* image_gradient);

  // Throws meshinv::Error before set_target().
  loss::ChamferMask& mask_loss();

 private:
  void add_pixel_term(const render::RenderResult& rendered, LossTerms& terms,
                      Image* image_gradient);
  void add_feature_term(const render::RenderResult& rendered, LossTerms& terms,
                        Image* image_gradient);

  InversionOptions options_;
  Image signed_target_;
  std::optional<loss::ChamferMask> mask_loss_;
  std::optional<loss::ChamferTexturePixel> pixel_loss_;
  std::optional<loss::VggFeatures> vgg_;  // set when the feature term is on
  std::optional<loss::ChamferTextureFeature> feature_loss_;
  Image term_gradient_;  // one term's d / d rendered image
  PlanarMap feature_gradient_;
};

}  // namespace meshinv::inversion
