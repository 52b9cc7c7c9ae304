#include "core/loss/chamfer_texture.h"

#include "geometry/error.h"

namespace meshinv::loss {

namespace {

void gather(const TexturePoints& points, const std::vector<int>& subset, TexturePoints& out) {
  const Eigen::Index n = Eigen::Index(subset.size());
  out.positions.resize(n, 2);
  out.attributes.resize(n, points.attributes.cols());
  for (Eigen::Index k = 0; k < n; ++k) {
    out.positions.row(k) = points.positions.row(subset[size_t(k)]);
  }
  for (Eigen::Index c = 0; c < points.attributes.cols(); ++c) {
    for (Eigen::Index k = 0; k < n; ++k) {
      out.attributes(k, c) = points.attributes(subset[size_t(k)], c);
    }
  }
}

void check_points(const TexturePoints& points, const char* which) {
  if (points.positions.rows() != points.attributes.rows()) {
    throw Error(std::string("Chamfer texture: the ") + which + " has " +
                std::to_string(points.positions.rows()) + " positions but " +
                std::to_string(points.attributes.rows()) + " attribute rows");
  }
}

}  // namespace

ChamferTexture::ChamferTexture(const ChamferTextureSettings& settings, std::uint64_t seed)
    : settings_(settings), subset_(seed), matcher_(settings.threads) {
  if (settings.resolution < 1) throw Error("Chamfer texture: the resolution must be >= 1");
}

const ChamferTextureValue& ChamferTexture::evaluate(const TexturePoints& prediction,
                                                    const TexturePoints& target,
                                                    ChamferDirections directions) {
  check_points(prediction, "prediction");
  check_points(target, "target");
  const Eigen::Index channels = prediction.attributes.cols();
  if (target.attributes.cols() != channels) {
    throw Error("Chamfer texture: the prediction has " + std::to_string(channels) +
                " channels, the target " + std::to_string(target.attributes.cols()));
  }
  if (!(directions.to_target >= 0) || !(directions.to_prediction >= 0)) {
    throw Error("Chamfer texture: the directions' weights must be >= 0");
  }
  ChamferTextureValue& r = result_;
  r.gradient.setZero(prediction.attributes.rows(), channels);
  r.warning.clear();
  r.to_target = r.to_prediction = 0;
  if (prediction.positions.rows() == 0 || target.positions.rows() == 0) {
    r.to_target = r.to_prediction = kEmptyInputLoss;
    r.value = (directions.to_target + directions.to_prediction) * kEmptyInputLoss;
    r.prediction_subset.clear();
    r.target_subset.clear();
    r.warning = prediction.positions.rows() == 0
                    ? "Chamfer texture: nothing rendered (no predicted point); loss set to 1e4"
                    : "Chamfer texture: the target mask is empty; loss set to 1e4";
    return r;
  }
  r.prediction_subset = subset_.draw(int(prediction.positions.rows()), settings_.resolution);
  r.target_subset = subset_.draw(int(target.positions.rows()), settings_.resolution);
  gather(prediction, r.prediction_subset, prediction_);
  gather(target, r.target_subset, target_);

  const WeightedCost cost{settings_.spatial_offset(), settings_.spatial_slope,
                          settings_.attribute_offset};
  // The reverse matches come from the same sweep, at a small extra cost: only when weighted.
  const bool reverse = directions.to_prediction > 0;
  matcher_.match_weighted(prediction_.positions, prediction_.attributes, target_.positions,
                          target_.attributes, cost, &to_target_,
                          reverse ? &to_prediction_ : nullptr);

  const Eigen::Index na = prediction_.positions.rows(), nb = target_.positions.rows();
  // d cost(i, j) / d a_i = w_xy(i, j)·2(a_i − b_j).
  auto add_gradient = [&](Eigen::Index i, Eigen::Index j, double scale) {
    const double w = cost.spatial_weight(
        (prediction_.positions.row(i) - target_.positions.row(j)).squaredNorm());
    r.gradient.row(r.prediction_subset[size_t(i)]) +=
        (scale * w * 2) * (prediction_.attributes.row(i) - target_.attributes.row(j));
  };
  double sum = 0;
  for (Eigen::Index i = 0; i < na; ++i) {
    sum += to_target_.cost[size_t(i)];
    if (directions.to_target > 0) {
      add_gradient(i, to_target_.index[size_t(i)], directions.to_target / double(na));
    }
  }
  r.to_target = sum / double(na);
  if (reverse) {
    double sum_back = 0;
    for (Eigen::Index j = 0; j < nb; ++j) {
      sum_back += to_prediction_.cost[size_t(j)];
      add_gradient(to_prediction_.index[size_t(j)], j, directions.to_prediction / double(nb));
    }
    r.to_prediction = sum_back / double(nb);
  }
  r.value = directions.to_target * r.to_target + directions.to_prediction * r.to_prediction;
  return r;
}

}  // namespace meshinv::loss
