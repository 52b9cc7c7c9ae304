#include "core/loss/chamfer_texture_pixel.h"

#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "geometry/error.h"
#include "tests/support/finite_difference.h"

using namespace meshinv;
using namespace meshinv::loss;

namespace {

Image random_image(int w, int h, std::mt19937& rng) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  Image image(w, h, 3);
  for (float& v : image.pixels) v = u(rng);
  return image;
}

Image disc(int w, int h, double cx, double cy, double r) {
  Image mask(w, h, 1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      mask.at(x, y, 0) = std::hypot((2 * x + 1.0) / w - 1 - cx, 1 - (2 * y + 1.0) / h - cy) < r;
  return mask;
}

}  // namespace

TEST_CASE(
    "Chamfer texture pixel: gradient w.r.t. the rendered image matches central differences, "
    "render → photo and with the reverse direction") {
  std::mt19937 rng(4);
  const int size = 24;
  const Image target = random_image(size, size, rng), target_mask = disc(size, size, 0.1, 0, 0.7);
  Image rendered = random_image(size, size, rng);
  const Image rendered_mask = disc(size, size, -0.1, 0.1, 0.6);
  ChamferTextureSettings settings;
  settings.resolution = 200;  // the target (~300 points) is drawn
  for (const ChamferDirections directions : {kPredictionToTarget, ChamferDirections{1, 0.8}}) {
    CAPTURE(directions.to_prediction);
    Image gradient;
    const ChamferTextureValue value = ChamferTexturePixel(target, target_mask, settings, 3)
                                          .evaluate(rendered, rendered_mask, &gradient, directions);
    CHECK((value.to_prediction > 0) == (directions.to_prediction > 0));
    auto loss = [&] {
      return ChamferTexturePixel(target, target_mask, settings, 3)
          .evaluate(rendered, rendered_mask, nullptr, directions)
          .value;
    };
    double largest = 0;
    for (size_t k = 0; k < rendered.pixels.size(); k += 7) {
      const double numeric = test::central_difference(rendered.pixels[k], 1.0f / 4096, loss);
      CHECK(gradient.pixels[k] == doctest::Approx(numeric).epsilon(1e-4).scale(1e-4));
      largest = std::max(largest, std::abs(numeric));
    }
    CHECK(largest > 1e-3);
  }
}

TEST_CASE("Chamfer texture pixel: the reverse direction sees the photo colour a render lacks") {
  // The photo: a disc, red on the left half, black on the right. A render of the disc all black
  // (the tyre-and-shadow colours): every rendered colour occurs near in the photo, so
  // render → photo stays close to its floor of 1, but the photo's red has no rendered match:
  // photo → render is ½·(4 + 1) + ½·1 (red to black: |Δc|² = 4).
  const int size = 32;
  const Image mask = disc(size, size, 0, 0, 0.8);
  Image photo(size, size, 3), black(size, size, 3);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      for (int c = 0; c < 3; ++c) {
        photo.at(x, y, c) = c == 0 && x < size / 2 ? 1.0f : -1.0f;
        black.at(x, y, c) = -1;
      }
    }
  }
  ChamferTexturePixel loss(photo, mask, ChamferTextureSettings(), 2);
  const ChamferDirections both{1, 1};
  const ChamferTextureValue same = loss.evaluate(photo, mask, nullptr, both);
  // The floor w_xy·(0 + ε_a) = 1, but for the rendered colours sampled bilinearly at pixel
  // corners (mask2proj), which blend red and black along the middle.
  CHECK(same.to_target < 1.06);
  CHECK(same.to_prediction == doctest::Approx(1.0));
  const ChamferTextureValue all_black = loss.evaluate(black, mask, nullptr, both);
  MESSAGE("render -> photo " << all_black.to_target << ", photo -> render "
                             << all_black.to_prediction);
  CHECK(all_black.to_target < 1.3);
  CHECK(all_black.to_prediction == doctest::Approx(0.5 * 5 + 0.5 * 1));
  CHECK(all_black.value == doctest::Approx(all_black.to_target + all_black.to_prediction));
}

TEST_CASE("Chamfer texture pixel: nothing rendered or an empty target gives the large loss") {
  std::mt19937 rng(5);
  const Image image = random_image(16, 16, rng), mask = disc(16, 16, 0, 0, 0.5);
  Image gradient;
  ChamferTexturePixel loss(image, mask, ChamferTextureSettings(), 1);
  const ChamferTextureValue& nothing = loss.evaluate(image, Image(16, 16, 1), &gradient);
  CHECK(nothing.value == kEmptyInputLoss);
  CHECK_FALSE(nothing.warning.empty());
  for (const float g : gradient.pixels) CHECK(g == 0.0f);
  ChamferTexturePixel empty_target(image, Image(16, 16, 1), ChamferTextureSettings(), 1);
  const ChamferTextureValue& v = empty_target.evaluate(image, mask, &gradient);
  CHECK(v.value == kEmptyInputLoss);
  CHECK_FALSE(std::isnan(v.value));
  CHECK_FALSE(v.warning.empty());
}

TEST_CASE("Chamfer texture pixel: mismatched sizes are errors naming the image") {
  std::mt19937 rng(6);
  const Image image = random_image(16, 16, rng), mask = disc(16, 16, 0, 0, 0.5);
  ChamferTexturePixel loss(image, mask, ChamferTextureSettings(), 1);
  CHECK_THROWS_WITH_AS(loss.evaluate(random_image(16, 12, rng), disc(16, 12, 0, 0, 0.5), nullptr),
                       doctest::Contains("rendered image"), Error);
  CHECK_THROWS_WITH_AS(loss.evaluate(image, disc(12, 16, 0, 0, 0.5), nullptr),
                       doctest::Contains("rendered mask"), Error);
  CHECK_THROWS_AS(ChamferTexturePixel(Image(16, 16, 4), mask, ChamferTextureSettings(), 1), Error);
}
