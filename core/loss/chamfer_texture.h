#pragma once
// The Chamfer texture loss on point sets (method-reference §5.2, §5.3): a random subset of at most
// `resolution` points per side, the cost w_xy(D_p)·(D_c + ε_a) with
// w_xy = max(0.8976 + D_p, 1) (squared NDC distance D_p, squared attribute distance D_c), and
//   L = a·mean_i min_j cost(i, j) + b·mean_j min_i cost(i, j)
// with the directions' weights (a, b): (1, 0), prediction → target, at the pixel level; (½, ½) at
// the feature level; (1, b) for the pixel level with our reverse direction (issue 19).
// The spatial term is a weight only: the gradient is w.r.t. the prediction's attributes.
// chamfer_texture_pixel.h and chamfer_texture_feature.h build the point sets from images.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/loss/loss_options.h"
#include "core/loss/nearest_match.h"
#include "core/loss/random_subset.h"

namespace meshinv::loss {

// Points with NDC positions (mask2proj coordinates) and one attribute vector each (a colour or a
// feature).
struct TexturePoints {
  Eigen::MatrixX2d positions;  // #P by 2
  Eigen::MatrixXd attributes;  // #P by D
};

// The weights of the two directions (≥ 0): to_target of mean_i min_j cost(i, j) (every predicted
// point near some target point), to_prediction of mean_j min_i cost(i, j) (every target point
// near some predicted point).
struct ChamferDirections {
  double to_target = 1, to_prediction = 0;
};
inline constexpr ChamferDirections kPredictionToTarget{1, 0};  // the pixel level (§5.2)
inline constexpr ChamferDirections kBothDirections{0.5, 0.5};  // the feature level (§5.3)

struct ChamferTextureValue {
  double value = 0;  // the weighted sum of the two directions' means
  // The unweighted means of the two directions; to_prediction stays 0 when its weight is 0 (it is
  // then not computed).
  double to_target = 0, to_prediction = 0;
  Eigen::MatrixXd gradient;  // #P by D: d value / d prediction attributes; 0 off the subset
  std::vector<int> prediction_subset, target_subset;  // the indices drawn this time
  // Set when a point set was empty: both means are kEmptyInputLoss, the value their weighted sum,
  // the gradient 0.
  std::string warning;
};

// Keeps the random stream and the matcher's buffers across calls. Each call draws fresh subsets,
// as the reference does; the same seed gives the same sequence of subsets.
class ChamferTexture {
 public:
  ChamferTexture(const ChamferTextureSettings& settings, std::uint64_t seed);

  // Throws meshinv::Error when the attribute counts differ, a value is not finite or a direction's
  // weight is negative.
  const ChamferTextureValue& evaluate(const TexturePoints& prediction, const TexturePoints& target,
                                      ChamferDirections directions);

  const ChamferTextureSettings& settings() const { return settings_; }

 private:
  ChamferTextureSettings settings_;
  RandomSubset subset_;
  NearestMatcher matcher_;
  TexturePoints prediction_, target_;  // the drawn subsets
  Matches to_target_, to_prediction_;
  ChamferTextureValue result_;
};

}  // namespace meshinv::loss
