#include "core/loss/chamfer_texture.h"

#include <doctest/doctest.h>

#include <random>

#include "geometry/error.h"
#include "tests/support/finite_difference.h"

using namespace meshinv;
using namespace meshinv::loss;

namespace {

TexturePoints random_points(int n, int channels, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  TexturePoints p{Eigen::MatrixX2d(n, 2), Eigen::MatrixXd(n, channels)};
  for (double& v : p.positions.reshaped()) v = u(rng);
  for (double& v : p.attributes.reshaped()) v = u(rng);
  return p;
}

// The loss by its definition, over the full matrix of the drawn subsets.
double direct_value(const TexturePoints& a, const TexturePoints& b, const std::vector<int>& sa,
                    const std::vector<int>& sb, const ChamferTextureSettings& s,
                    const ChamferDirections& directions) {
  const double eps = 1 - std::pow(2 * s.spatial_slope * s.spatial_threshold, 2);
  Eigen::MatrixXd cost(sa.size(), sb.size());
  for (size_t i = 0; i < sa.size(); ++i) {
    for (size_t j = 0; j < sb.size(); ++j) {
      const double dp = (a.positions.row(sa[i]) - b.positions.row(sb[j])).squaredNorm();
      const double dc = (a.attributes.row(sa[i]) - b.attributes.row(sb[j])).squaredNorm();
      cost(Eigen::Index(i), Eigen::Index(j)) =
          std::max(eps + s.spatial_slope * dp, 1.0) * (dc + s.attribute_offset);
    }
  }
  return directions.to_target * cost.rowwise().minCoeff().mean() +
         directions.to_prediction * cost.colwise().minCoeff().mean();
}

}  // namespace

TEST_CASE("Chamfer texture: value equals the full-matrix definition on the drawn subsets") {
  std::mt19937 rng(1);
  ChamferTextureSettings settings;
  settings.resolution = 150;
  for (const int channels : {3, 12}) {
    for (const ChamferDirections directions :
         {kPredictionToTarget, kBothDirections, ChamferDirections{1, 0.7},
          ChamferDirections{0, 2}}) {
      const TexturePoints a = random_points(400, channels, rng),
                          b = random_points(120, channels, rng);
      ChamferTexture chamfer(settings, 5);
      const ChamferTextureValue& v = chamfer.evaluate(a, b, directions);
      CHECK(v.prediction_subset.size() == 150);
      CHECK(v.target_subset.size() == 120);
      CHECK(v.warning.empty());
      CHECK(v.value == doctest::Approx(direct_value(a, b, v.prediction_subset, v.target_subset,
                                                    settings, directions))
                           .epsilon(1e-12));
      CHECK(v.value == doctest::Approx(directions.to_target * v.to_target +
                                       directions.to_prediction * v.to_prediction)
                           .epsilon(1e-15));
      CHECK(v.to_target > 0);
      CHECK((v.to_prediction > 0) == (directions.to_prediction > 0));
    }
  }
}

TEST_CASE("Chamfer texture: gradient matches central differences for every direction weighting") {
  std::mt19937 rng(2);
  ChamferTextureSettings settings;
  settings.resolution = 60;  // both sides drawn: points off the subset get no gradient
  for (const int channels : {3, 9}) {
    for (const ChamferDirections directions :
         {kPredictionToTarget, kBothDirections, ChamferDirections{1, 0.7},
          ChamferDirections{0, 2}}) {
      TexturePoints a = random_points(80, channels, rng);
      const TexturePoints b = random_points(70, channels, rng);
      const uint64_t seed = 11;
      const Eigen::MatrixXd gradient =
          ChamferTexture(settings, seed).evaluate(a, b, directions).gradient;
      // The same seed draws the same subsets, so the loss is a fixed function of a's attributes.
      auto loss = [&] { return ChamferTexture(settings, seed).evaluate(a, b, directions).value; };
      int zero = 0;
      for (Eigen::Index i = 0; i < a.attributes.rows(); ++i) {
        for (Eigen::Index c = 0; c < channels; ++c) {
          const double numeric = test::central_difference(a.attributes(i, c), 1e-6, loss);
          CHECK(gradient(i, c) == doctest::Approx(numeric).epsilon(1e-6).scale(1e-3));
          zero += gradient(i, c) == 0;
        }
      }
      CHECK(zero >= 20 * channels);  // the 20 undrawn points
    }
  }
}

TEST_CASE("Chamfer texture: empty point sets give the large loss with a zero gradient") {
  std::mt19937 rng(3);
  ChamferTexture chamfer(ChamferTextureSettings(), 1);
  const TexturePoints some = random_points(10, 3, rng);
  const TexturePoints none{Eigen::MatrixX2d(0, 2), Eigen::MatrixXd(0, 3)};
  for (const auto& [prediction, target] :
       {std::pair{&none, &some}, std::pair{&some, &none}, std::pair{&none, &none}}) {
    const ChamferTextureValue& v = chamfer.evaluate(*prediction, *target, kBothDirections);
    CHECK(v.value == kEmptyInputLoss);
    CHECK(v.gradient.rows() == prediction->positions.rows());
    CHECK(v.gradient.cwiseAbs().sum() == 0);
    CHECK_FALSE(v.warning.empty());
  }
  const TexturePoints other_channels = random_points(10, 4, rng);
  CHECK_THROWS_AS(chamfer.evaluate(some, other_channels, kBothDirections), Error);
}
