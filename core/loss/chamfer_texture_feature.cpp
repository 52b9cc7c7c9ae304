#include "core/loss/chamfer_texture_feature.h"

#include <algorithm>
#include <string>

#include "core/loss/mask_points.h"
#include "core/loss/point_sampling.h"
#include "geometry/error.h"

namespace meshinv::loss {

namespace {

std::string map_size(const PlanarMap& map) {
  return std::to_string(map.channels) + "x" + std::to_string(map.height) + "x" +
         std::to_string(map.width);
}

}  // namespace

FeaturePoints feature_points(const PlanarMap& features, const Image& mask) {
  if (features.width < 1 || features.height < 1 || features.channels < 1) {
    throw Error("Chamfer texture features: the feature map " + map_size(features) + " is empty");
  }
  const int factor = mask.width / features.width;  // as the reference: image width // map width
  if (factor < 1 || mask.channels < 1 || mask.height / factor != features.height ||
      mask.width / factor != features.width) {
    throw Error("Chamfer texture features: a " + std::to_string(mask.width) + "x" +
                std::to_string(mask.height) + " mask does not pool to the " + map_size(features) +
                " feature map");
  }
  FeaturePoints out;
  out.points.positions = mask_points(pooled_mask(mask, factor)).positions;
  Eigen::MatrixXd samples = sample_at_points(features, out.points.positions);
  out.norms = samples.rowwise().norm().cwiseMax(kFeatureNormEpsilon);
  out.points.attributes = samples.array().colwise() / out.norms.array();
  return out;
}

ChamferTextureFeature::ChamferTextureFeature(const PlanarMap& target_features,
                                             const Image& target_mask,
                                             const ChamferTextureSettings& settings,
                                             std::uint64_t seed)
    : channels_(target_features.channels),
      height_(target_features.height),
      width_(target_features.width),
      target_(feature_points(target_features, target_mask)),
      chamfer_(settings, seed) {}

const ChamferTextureValue& ChamferTextureFeature::evaluate(const PlanarMap& features,
                                                           const Image& rendered_mask,
                                                           PlanarMap* gradient) {
  if (features.channels != channels_ || features.height != height_ || features.width != width_) {
    throw Error("Chamfer texture features: the rendered feature map is " + map_size(features) +
                " but the target's is " + std::to_string(channels_) + "x" +
                std::to_string(height_) + "x" + std::to_string(width_));
  }
  prediction_ = feature_points(features, rendered_mask);
  const ChamferTextureValue& value =
      chamfer_.evaluate(prediction_.points, target_.points, kBothDirections);
  if (gradient) {
    *gradient = PlanarMap(features.channels, features.height, features.width);
    // Through n = s / max(|s|, ε): ds = (g − n (n·g)) / |s| where |s| > ε, else g / ε.
    const Eigen::MatrixXd& n = prediction_.points.attributes;
    Eigen::MatrixXd sample_gradient = value.gradient;
    for (Eigen::Index i = 0; i < n.rows(); ++i) {
      const double norm = prediction_.norms[i];
      if (norm > kFeatureNormEpsilon) {
        const double along = n.row(i).dot(value.gradient.row(i));
        sample_gradient.row(i) = (value.gradient.row(i) - along * n.row(i)) / norm;
      } else {
        sample_gradient.row(i) = value.gradient.row(i) / kFeatureNormEpsilon;
      }
    }
    sample_at_points_adjoint(sample_gradient, prediction_.points.positions, *gradient);
  }
  return value;
}

}  // namespace meshinv::loss
