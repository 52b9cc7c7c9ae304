#include <doctest/doctest.h>

#include "geometry/error.h"
#include "geometry/metrics/masked_psnr.h"
#include "geometry/metrics/masked_ssim.h"

using namespace meshinv;
using namespace meshinv::metrics;

namespace {

Image filled(int w, int h, int c, float value) {
  Image image(w, h, c);
  std::fill(image.pixels.begin(), image.pixels.end(), value);
  return image;
}

}  // namespace

TEST_CASE("masked PSNR: hand-computed, region only, identical images capped") {
  Image a = filled(8, 6, 3, 0.5f), b = filled(8, 6, 3, 0.6f);
  Image region = filled(8, 6, 1, 0.0f);
  for (int x = 0; x < 4; ++x) region.at(x, 2, 0) = 1.0f;
  b.at(7, 5, 0) = 0.0f;  // outside the region: ignored
  CHECK(masked_psnr(a, b, region) == doctest::Approx(20.0).epsilon(1e-5));
  CHECK(masked_psnr(a, a, region) == kMaximumPsnr);
  CHECK_THROWS_AS(masked_psnr(a, b, filled(8, 6, 1, 0.0f)), Error);
  CHECK_THROWS_AS(masked_psnr(a, filled(8, 5, 3, 0.5f), region), Error);
}

TEST_CASE("masked SSIM: 1 for identical images, the luminance term for two constants") {
  Image a = filled(16, 16, 3, 0.5f), b = filled(16, 16, 3, 0.6f);
  const Image region = filled(16, 16, 1, 1.0f);
  CHECK(masked_ssim(a, a, region) == doctest::Approx(1.0));
  // Constant images: σ = 0, so SSIM = (2·μa·μb + C1)/(μa² + μb² + C1).
  CHECK(masked_ssim(a, b, region) ==
        doctest::Approx((2 * 0.5 * 0.6 + kSsimC1) / (0.25 + 0.36 + kSsimC1)).epsilon(1e-6));
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 16; ++x) a.at(x, y, 1) = float((x + y) % 2);
  }
  CHECK(masked_ssim(a, b, region) < 0.9);
}
