#pragma once
// The feature-level Chamfer texture loss (method-reference §5.3), both directions, on generic
// feature maps (VGG-19 relu3_1 in the reference: 256 × H/4 × W/4):
// - each side's mask (H × W) is average-pooled by the factor W / w of the feature map (w wide) and
//   thresholded at 0.5;
// - its foreground cells become mask2proj points, where the feature map is bilinearly sampled
//   (grid_sample_from_vtx) and each sample L2-normalised over channels (F.normalize, ε = 1e-12);
// - the Chamfer texture cost of chamfer_texture.h, both directions.
// The gradient reaches the rendered feature map through the normalisation and the sampling.
#include <cstdint>

#include "core/loss/chamfer_texture.h"
#include "geometry/image_io.h"
#include "geometry/planar_map.h"

namespace meshinv::loss {

// F.normalize's ε: samples with a smaller norm are divided by ε instead.
inline constexpr double kFeatureNormEpsilon = 1e-12;

// Sampled, normalised feature points, with what the backward pass needs.
struct FeaturePoints {
  TexturePoints points;   // normalised attributes
  Eigen::VectorXd norms;  // #P: max(|sample|, ε) before normalisation
};

// The feature points of `features` (C × h × w) under `mask` (H × W × ≥1). Throws meshinv::Error
// when the mask is smaller than the feature map or the pooling factor does not give an h × w mask.
FeaturePoints feature_points(const PlanarMap& features, const Image& mask);

// Built once per photo (the target's features are fixed); evaluate() once per render.
class ChamferTextureFeature {
 public:
  ChamferTextureFeature(const PlanarMap& target_features, const Image& target_mask,
                        const ChamferTextureSettings& settings, std::uint64_t seed);

  // L_feat of the rendered feature map (C × h × w, as the target's) under the rendered hard mask.
  // When `gradient` is not null it is set to d L_feat / d features (C × h × w).
  const ChamferTextureValue& evaluate(const PlanarMap& features, const Image& rendered_mask,
                                      PlanarMap* gradient);

  const FeaturePoints& target() const { return target_; }
  const FeaturePoints& prediction() const { return prediction_; }  // of the last evaluate()

 private:
  int channels_, height_, width_;
  FeaturePoints target_, prediction_;
  ChamferTexture chamfer_;
};

}  // namespace meshinv::loss
