#include "core/nn/spectral_norm.h"

#include <doctest/doctest.h>

#include <Eigen/SVD>

#include "core/nn/adam.h"
#include "tests/core/nn/gradient_check.h"

using namespace meshinv;
using namespace meshinv::nn;

TEST_CASE(
    "spectral norm folds the stored u and v and power iteration finds the top singular value") {
  std::mt19937 rng(12);
  SpectralNorm sn("blk1.conv1", {6, 4, 3, 3});
  test::fill_normal(sn.weight_orig.value, rng);
  test::fill_normal(sn.u, rng);
  test::fill_normal(sn.v, rng);
  const Tensor u = sn.u, v = sn.v;
  Tensor weight;
  sn.normalize(weight, false);
  const Eigen::Map<const MatrixXfR> w(sn.weight_orig.value.data(), 6, 36);
  const float sigma = u.flat().dot(w * v.flat());
  CHECK(sn.sigma() == doctest::Approx(sigma));
  CHECK((weight.flat() - sn.weight_orig.value.flat() / sigma).cwiseAbs().maxCoeff() < 1e-6f);
  CHECK(sn.u.flat() == u.flat());  // inference leaves u, v as stored

  for (int i = 0; i < 50; ++i) sn.normalize(weight, true);
  const Eigen::JacobiSVD<Eigen::MatrixXf> svd(w);
  CHECK(sn.sigma() == doctest::Approx(svd.singularValues()[0]).epsilon(1e-4));
  CHECK(sn.u.flat().norm() == doctest::Approx(1));
}

TEST_CASE("spectral_norm_backward matches central differences with u and v held fixed") {
  std::mt19937 rng(13);
  SpectralNorm sn("conv", {5, 3, 3, 3});
  test::fill_normal(sn.weight_orig.value, rng);
  test::fill_normal(sn.u, rng);
  Tensor weight;
  sn.normalize(weight, true);  // u, v from one power iteration, then held
  const Tensor upstream = test::random_tensor(weight.shape(), rng);
  sn.backward(upstream);
  const Tensor gradient = sn.weight_orig.gradient;
  test::check_directional_derivatives(
      "weight_orig", sn.weight_orig.value, gradient,
      [&] {
        Tensor w;
        sn.normalize(w, false);
        return test::dot(w, upstream);
      },
      rng);
}

TEST_CASE("adam follows torch.optim.Adam's update and minimises a quadratic") {
  Parameter p;
  p.resize({3, 1, 1, 1});
  p.value.flat() << 1.0f, -2.0f, 0.5f;
  Adam adam({&p}, {0.1f, 0.9f, 0.999f, 1e-8f});
  // First step: m̂ = g, v̂ = g², so every coordinate moves by lr·sign(g).
  p.gradient.flat() = 2.0f * p.value.flat();
  adam.step();
  CHECK(p.value.flat()[0] == doctest::Approx(0.9));
  CHECK(p.value.flat()[1] == doctest::Approx(-1.9));
  // Second step by hand, in double.
  const double g1 = 2.0, g2 = 2.0 * 0.9;
  const double m = 0.9 * 0.1 * g1 + 0.1 * g2, v = 0.999 * 0.001 * g1 * g1 + 0.001 * g2 * g2;
  const double expected =
      0.9 - 0.1 / (1 - 0.81) * m / (std::sqrt(v) / std::sqrt(1 - 0.999 * 0.999) + 1e-8);
  adam.zero_gradients();
  CHECK(p.gradient.flat().isZero());
  p.gradient.flat() = 2.0f * p.value.flat();
  adam.step();
  CHECK(p.value.flat()[0] == doctest::Approx(expected).epsilon(1e-5));
  for (int i = 0; i < 500; ++i) {
    p.gradient.flat() = 2.0f * p.value.flat();
    adam.step();
  }
  CHECK(p.value.flat().cwiseAbs().maxCoeff() < 0.05f);
}
