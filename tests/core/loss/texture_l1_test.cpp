#include "core/loss/texture_l1.h"

#include <doctest/doctest.h>

#include <random>

#include "core/loss/loss_options.h"
#include "geometry/error.h"
#include "tests/support/finite_difference.h"

using namespace meshinv;
using namespace meshinv::loss;

TEST_CASE("L1 texture loss: mean over the target mask with a matching gradient") {
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  Image rendered(12, 10, 3), target(12, 10, 3), mask(12, 10, 1);
  for (float& v : rendered.pixels) v = u(rng);
  for (float& v : target.pixels) v = u(rng);
  for (int y = 2; y < 8; ++y)
    for (int x = 3; x < 9; ++x) mask.at(x, y, 0) = 1.0f;
  double expected = 0;
  for (int y = 2; y < 8; ++y)
    for (int x = 3; x < 9; ++x)
      for (int c = 0; c < 3; ++c) expected += std::abs(rendered.at(x, y, c) - target.at(x, y, c));
  const ImageLossValue v = l1_texture_loss(rendered, target, mask);
  CHECK(v.value == doctest::Approx(expected / (36 * 3)));
  for (size_t k = 0; k < rendered.pixels.size(); k += 3) {
    const double numeric = test::central_difference(rendered.pixels[k], 1.0f / 4096, [&] {
      return l1_texture_loss(rendered, target, mask).value;
    });
    CHECK(v.gradient.pixels[k] == doctest::Approx(numeric).epsilon(1e-4).scale(1e-6));
  }
  const ImageLossValue empty = l1_texture_loss(rendered, target, Image(12, 10, 1));
  CHECK(empty.value == kEmptyInputLoss);
  CHECK_FALSE(empty.warning.empty());
  CHECK_THROWS_AS(l1_texture_loss(rendered, Image(12, 10, 1), mask), Error);
}
