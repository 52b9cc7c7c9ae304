#include "core/loss/chamfer_texture_feature.h"

#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "geometry/error.h"
#include "tests/support/finite_difference.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::loss;

namespace {

Image disc(int w, int h, double cx, double cy, double r) {
  Image mask(w, h, 1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      mask.at(x, y, 0) = std::hypot((2 * x + 1.0) / w - 1 - cx, 1 - (2 * y + 1.0) / h - cy) < r;
  return mask;
}

}  // namespace

TEST_CASE("Chamfer texture feature: points are pooled and unit length") {
  std::mt19937 rng(7);
  const PlanarMap features = test::random_map(8, 16, 16, rng);
  const FeaturePoints points = feature_points(features, disc(64, 64, 0, 0, 0.5));
  REQUIRE(points.points.positions.rows() > 20);
  CHECK(points.points.positions.rows() < 16 * 16 / 2);
  for (Eigen::Index i = 0; i < points.points.attributes.rows(); ++i) {
    CHECK(points.points.attributes.row(i).norm() == doctest::Approx(1.0));
  }
  CHECK_THROWS_AS(feature_points(features, disc(60, 64, 0, 0, 0.5)), Error);  // pools to 15 × 16
}

TEST_CASE("Chamfer texture feature: gradient w.r.t. the features matches central differences") {
  std::mt19937 rng(8);
  const PlanarMap target = test::random_map(6, 12, 12, rng);
  PlanarMap rendered = test::random_map(6, 12, 12, rng);
  const Image target_mask = disc(48, 48, 0.1, 0, 0.7), rendered_mask = disc(48, 48, -0.1, 0.1, 0.6);
  ChamferTextureSettings settings;
  settings.resolution = 50;  // ~70 cells per side: both drawn
  PlanarMap gradient;
  ChamferTextureFeature(target, target_mask, settings, 9)
      .evaluate(rendered, rendered_mask, &gradient);
  auto loss = [&] {
    return ChamferTextureFeature(target, target_mask, settings, 9)
        .evaluate(rendered, rendered_mask, nullptr)
        .value;
  };
  double largest = 0;
  for (Eigen::Index k = 0; k < rendered.values.size(); k += 3) {
    const double numeric = test::central_difference(rendered.values[k], 1.0f / 2048, loss);
    CHECK(gradient.values[k] == doctest::Approx(numeric).epsilon(2e-3).scale(1e-4));
    largest = std::max(largest, std::abs(numeric));
  }
  CHECK(largest > 1e-3);
}

TEST_CASE("Chamfer texture feature: empty masks give the large loss and mismatched maps an error") {
  std::mt19937 rng(9);
  const PlanarMap features = test::random_map(4, 8, 8, rng);
  ChamferTextureFeature loss(features, disc(32, 32, 0, 0, 0.6), ChamferTextureSettings(), 1);
  PlanarMap gradient;
  const ChamferTextureValue& v = loss.evaluate(features, Image(32, 32, 1), &gradient);
  CHECK(v.value == kEmptyInputLoss);
  CHECK_FALSE(v.warning.empty());
  CHECK(gradient.values.cwiseAbs().sum() == 0);
  CHECK_THROWS_AS(loss.evaluate(test::random_map(5, 8, 8, rng), Image(32, 32, 1), nullptr), Error);
}
