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
  CHECK(samples_with_mask(m) == 2);
  // real: sample 0 (0.5 + 3)/2, sample 1 (0·0.25 + 1·0.75)/1; sample 2 has no mask.
  CHECK(masked_hinge_loss(d, m, HingeTarget::real, 2, g) == doctest::Approx((1.75 + 0.75) / 2));
  CHECK(g.data()[4] == 0.0f);
  CHECK(masked_hinge_loss(d, m, HingeTarget::fake, 2, g) == doctest::Approx((0.75 + 1.75) / 2));
  CHECK(masked_hinge_loss(d, m, HingeTarget::generator, 2, g) ==
        doctest::Approx((0.75 + -0.75) / 2));
}

TEST_CASE("masked_hinge_loss and least_squares_loss gradients match central differences") {
  std::mt19937 rng(4);
  nn::Tensor d = meshinv::test::random_tensor({3, 1, 4, 4}, rng);
  nn::Tensor m = meshinv::test::random_tensor({3, 1, 4, 4}, rng);
  for (float& w : m.flat()) w = std::abs(w);
  for (HingeTarget target : {HingeTarget::real, HingeTarget::fake, HingeTarget::generator}) {
    nn::Tensor g, unused;
    masked_hinge_loss(d, m, target, 3, g);
    meshinv::test::check_directional_derivatives(
        "hinge", d, g, [&] { return masked_hinge_loss(d, m, target, 3, unused); }, rng, 1e-4f,
        1e-2);
  }
  nn::Tensor g, unused;
  CHECK(least_squares_loss(d, 1.0f, 3, g) > 0);
  meshinv::test::check_directional_derivatives(
      "lsgan", d, g, [&] { return least_squares_loss(d, 1.0f, 3, unused); }, rng);
  nn::Tensor zero(1, 1, 2, 2);
  zero.set_zero();
  CHECK(least_squares_loss(zero, 0.0f, 1, g) == 0.0);
  CHECK(least_squares_loss(zero, 1.0f, 1, g) == doctest::Approx(1.0));
}

TEST_CASE("a batch shared by two ranks: the shares' losses and gradients add up to the whole's") {
  std::mt19937 rng(5);
  nn::Tensor d = meshinv::test::random_tensor({4, 1, 3, 3}, rng);
  nn::Tensor m = meshinv::test::random_tensor({4, 1, 3, 3}, rng);
  for (float& w : m.flat()) w = std::abs(w);
  nn::Tensor d0(2, 1, 3, 3), d1(2, 1, 3, 3), m0(2, 1, 3, 3), m1(2, 1, 3, 3), g, g0, g1;
  std::copy(d.data(), d.data() + 18, d0.data());
  std::copy(d.data() + 18, d.data() + 36, d1.data());
  std::copy(m.data(), m.data() + 18, m0.data());
  std::copy(m.data() + 18, m.data() + 36, m1.data());
  const int masked = samples_with_mask(m0) + samples_with_mask(m1);
  const double whole = masked_hinge_loss(d, m, HingeTarget::real, masked, g);
  CHECK(masked_hinge_loss(d0, m0, HingeTarget::real, masked, g0) +
            masked_hinge_loss(d1, m1, HingeTarget::real, masked, g1) ==
        doctest::Approx(whole));
  CHECK(g0.data()[5] == g.data()[5]);
  CHECK(g1.data()[5] == g.data()[18 + 5]);
  CHECK(least_squares_loss(d0, 1.0f, 4, g0) + least_squares_loss(d1, 1.0f, 4, g1) ==
        doctest::Approx(least_squares_loss(d, 1.0f, 4, g)));
  CHECK(g1.data()[3] == g.data()[18 + 3]);
}
