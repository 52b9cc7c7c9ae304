#include "core/loss/point_sampling.h"

#include <doctest/doctest.h>

#include <random>

#include "core/loss/mask_points.h"
#include "geometry/error.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::loss;

namespace {

Eigen::MatrixX2d random_positions(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.1, 1.1);  // a few outside: zero padding
  Eigen::MatrixX2d p(n, 2);
  for (double& v : p.reshaped()) v = u(rng);
  return p;
}

}  // namespace

TEST_CASE("point sampling: align_corners lookups at mask points blend neighbouring pixels") {
  Image image(4, 2, 1);
  for (int x = 0; x < 4; ++x) {
    image.at(x, 0, 0) = float(x);
    image.at(x, 1, 0) = float(10 + x);
  }
  Image mask(4, 2, 1);
  mask.at(2, 0, 0) = mask.at(0, 1, 0) = 1.0f;
  const Eigen::MatrixX2d positions = mask_points(mask).positions;
  const Eigen::MatrixXd samples = sample_at_points(image, positions);
  // (col 2, row 0) reads x = 2·3/4 = 1.5, y = 0; (col 0, row 1) reads x = 0, y = 1·1/2.
  CHECK(samples(0, 0) == doctest::Approx(1.5));
  CHECK(samples(1, 0) == doctest::Approx(5.0));
  // Outside the map: zero padding.
  Eigen::MatrixX2d far(1, 2);
  far << 3.0, 0.0;
  CHECK(sample_at_points(image, far)(0, 0) == 0.0);
}

TEST_CASE("point sampling: the adjoint is the transpose for images and planar maps") {
  std::mt19937 rng(5);
  const Eigen::MatrixX2d positions = random_positions(300, rng);
  const PlanarMap map = test::random_map(5, 9, 13, rng);
  Image image(13, 9, 5);
  for (float& v : image.pixels) v = std::uniform_real_distribution<float>(-1, 1)(rng);
  const Eigen::MatrixXd g = Eigen::MatrixXd::Random(300, 5);

  PlanarMap map_gradient(5, 9, 13);
  sample_at_points_adjoint(g, positions, map_gradient);
  const double lhs = (sample_at_points(map, positions).array() * g.array()).sum();
  double rhs = 0;
  for (Eigen::Index i = 0; i < map.values.size(); ++i) {
    rhs += double(map.values[i]) * map_gradient.values[i];
  }
  CHECK(lhs == doctest::Approx(rhs).epsilon(1e-6));

  Image image_gradient(13, 9, 5);
  sample_at_points_adjoint(g, positions, image_gradient);
  const double image_lhs = (sample_at_points(image, positions).array() * g.array()).sum();
  double image_rhs = 0;
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    image_rhs += double(image.pixels[i]) * image_gradient.pixels[i];
  }
  CHECK(image_lhs == doctest::Approx(image_rhs).epsilon(1e-6));
  CHECK_THROWS_AS(
      sample_at_points_adjoint(Eigen::MatrixXd::Zero(300, 4), positions, image_gradient), Error);
}
