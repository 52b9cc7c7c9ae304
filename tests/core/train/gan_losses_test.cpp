#include "core/train/gan_losses.h"

#include <doctest/doctest.h>

#include "tests/core/nn/gradient_check.h"

using namespace meshinv;
using namespace meshinv::train;

TEST_CASE("masked hinge losses: per-sample masked means, empty masks left out") {
  nn::Tensor d(3, 1, 1, 2), m(3, 1, 1, 2), g;
  const float values[] = {0.5f, -2.0f, 3.0f, 0.0f, 7.0f, 7.0f};
  const float weights[] = {1.0f, 1.0f, 0.25f, 0.75f, 0.0f, 0.0f};
  std::copy(values, values + 6, d.data());
  std::copy(weights, weights + 6, m.data());
  // real: sample 0 (0.5 + 3)/2, sample 1 (0·0.25 + 1·0.75)/1; sample 2 has no mask.
  CHECK(masked_hinge_loss(d, m, HingeTarget::real, g) == doctest::Approx((1.75 + 0.75) / 2));
  CHECK(g.data()[4] == 0.0f);
  CHECK(masked_hinge_loss(d, m, HingeTarget::fake, g) == doctest::Approx((0.75 + 1.75) / 2));
  CHECK(masked_hinge_loss(d, m, HingeTarget::generator, g) == doctest::Approx((0.75 + -0.75) / 2));
}

TEST_CASE("masked_hinge_loss and least_squares_loss gradients match central differences") {
  std::mt19937 rng(4);
  nn::Tensor d = meshinv::test::random_tensor({3, 1, 4, 4}, rng);
  nn::Tensor m = meshinv::test::random_tensor({3, 1, 4, 4}, rng);
  for (float& w : m.flat()) w = std::abs(w);
  for (HingeTarget target : {HingeTarget::real, HingeTarget::fake, HingeTarget::generator}) {
    nn::Tensor g, unused;
    masked_hinge_loss(d, m, target, g);
    meshinv::test::check_directional_derivatives(
        "hinge", d, g, [&] { return masked_hinge_loss(d, m, target, unused); }, rng, 1e-4f, 1e-2);
  }
  nn::Tensor g, unused;
  CHECK(least_squares_loss(d, 1.0f, g) > 0);
  meshinv::test::check_directional_derivatives(
      "lsgan", d, g, [&] { return least_squares_loss(d, 1.0f, unused); }, rng);
  nn::Tensor zero(1, 1, 2, 2);
  zero.set_zero();
  CHECK(least_squares_loss(zero, 0.0f, g) == 0.0);
  CHECK(least_squares_loss(zero, 1.0f, g) == doctest::Approx(1.0));
}
