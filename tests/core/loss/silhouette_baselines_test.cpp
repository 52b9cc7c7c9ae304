#include "core/loss/silhouette_baselines.h"

#include <doctest/doctest.h>

#include <random>

#include "core/loss/loss_options.h"
#include "geometry/error.h"
#include "tests/support/finite_difference.h"

using namespace meshinv;
using namespace meshinv::loss;

namespace {

Image random_soft(int w, int h, std::mt19937& rng) {
  std::uniform_real_distribution<float> u(0.05f, 0.95f);
  Image soft(w, h, 1);
  for (float& v : soft.pixels) v = u(rng);
  return soft;
}

Image half_mask(int w, int h) {
  Image mask(w, h, 1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w / 2; ++x) mask.at(x, y, 0) = 1.0f;
  return mask;
}

}  // namespace

TEST_CASE("silhouette baselines: gradients match central differences") {
  std::mt19937 rng(1);
  Image soft = random_soft(20, 14, rng);
  const Image mask = half_mask(20, 14);
  for (const auto loss : {&iou_mask_loss, &l1_mask_loss}) {
    const Image gradient = loss(soft, mask).gradient;
    for (size_t k = 0; k < soft.pixels.size(); k += 5) {
      const double numeric = test::central_difference(soft.pixels[k], 1.0f / 4096,
                                                      [&] { return loss(soft, mask).value; });
      CHECK(gradient.pixels[k] == doctest::Approx(numeric).epsilon(1e-4).scale(1e-6));
    }
  }
}

TEST_CASE("silhouette baselines: a perfect silhouette costs nothing and an empty target warns") {
  const Image mask = half_mask(16, 16);
  CHECK(iou_mask_loss(mask, mask).value == doctest::Approx(0.0));
  CHECK(l1_mask_loss(mask, mask).value == 0.0);
  // Nothing rendered: IoU 0 and a gradient that grows the silhouette inside the mask.
  const ImageLossValue none = iou_mask_loss(Image(16, 16, 1), mask);
  CHECK(none.value == doctest::Approx(1.0));
  CHECK(none.gradient.at(2, 3, 0) < 0);
  CHECK(none.warning.empty());
  for (const auto loss : {&iou_mask_loss, &l1_mask_loss}) {
    const ImageLossValue v = loss(mask, Image(16, 16, 1));
    CHECK(v.value == kEmptyInputLoss);
    CHECK_FALSE(v.warning.empty());
    for (const float g : v.gradient.pixels) CHECK(g == 0.0f);
    CHECK_THROWS_AS(loss(Image(16, 15, 1), mask), Error);
  }
}
