#include "core/loss/chamfer_mask.h"

#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "core/loss/loss_options.h"
#include "core/loss/mask_points.h"
#include "geometry/error.h"
#include "tests/support/finite_difference.h"

using namespace meshinv;
using namespace meshinv::loss;

namespace {

Image disc(int w, int h, double r) {
  Image mask(w, h, 1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      mask.at(x, y, 0) = std::hypot((2 * x + 1.0) / w - 1, 1 - (2 * y + 1.0) / h) < r;
  return mask;
}

MatrixX3fR random_ndc(int n, std::mt19937& rng) {
  std::uniform_real_distribution<float> u(-0.9f, 0.9f);
  MatrixX3fR ndc(n, 3);
  for (float& v : ndc.reshaped()) v = u(rng);
  return ndc;
}

}  // namespace

TEST_CASE("Chamfer mask: value equals the full-matrix definition") {
  std::mt19937 rng(1);
  const Image mask = disc(40, 32, 0.6);
  const MatrixX3fR ndc = random_ndc(57, rng);
  const Eigen::MatrixX2d q = mask_points(mask).positions;
  const Eigen::MatrixX2d p = ndc.leftCols<2>().cast<double>();
  Eigen::MatrixXd d(p.rows(), q.rows());
  for (Eigen::Index i = 0; i < p.rows(); ++i)
    for (Eigen::Index j = 0; j < q.rows(); ++j) d(i, j) = (p.row(i) - q.row(j)).squaredNorm();
  const double expected = d.rowwise().minCoeff().mean() + d.colwise().minCoeff().mean();
  ChamferMask loss(mask, 2);
  CHECK(loss.evaluate(ndc).value == doctest::Approx(expected).epsilon(1e-12));
  CHECK(loss.evaluate(ndc).warning.empty());
}

TEST_CASE("Chamfer mask: gradient w.r.t. the NDC positions matches central differences") {
  std::mt19937 rng(2);
  // Few pixels and a tiny step: a pixel whose nearest vertex changes inside the step is a kink
  // of the loss that central differences cannot see through.
  ChamferMask loss(disc(24, 24, 0.5));
  MatrixX3fR ndc = random_ndc(100, rng);
  const MatrixX3fR gradient = loss.evaluate(ndc).gradient;
  auto value = [&] { return loss.evaluate(ndc).value; };
  for (Eigen::Index i = 0; i < ndc.rows(); ++i) {
    for (int k = 0; k < 3; ++k) {
      const double numeric = test::central_difference(ndc(i, k), 1.0f / (1 << 18), value);
      CHECK(gradient(i, k) == doctest::Approx(numeric).epsilon(1e-4).scale(1e-5));
    }
  }
}

TEST_CASE("Chamfer mask: an empty target mask or no vertices gives the large loss") {
  std::mt19937 rng(3);
  ChamferMask empty(Image(32, 32, 1));
  const ChamferMaskValue& v = empty.evaluate(random_ndc(10, rng));
  CHECK(v.value == kEmptyInputLoss);
  CHECK_FALSE(v.warning.empty());
  CHECK(v.gradient.rows() == 10);
  CHECK(v.gradient.cwiseAbs().sum() == 0);
  ChamferMask some(disc(32, 32, 0.5));
  CHECK(some.evaluate(MatrixX3fR(0, 3)).value == kEmptyInputLoss);
  MatrixX3fR bad = random_ndc(10, rng);
  bad(4, 1) = std::nanf("");
  CHECK_THROWS_WITH_AS(some.evaluate(bad), doctest::Contains("vertex 4"), Error);
}
