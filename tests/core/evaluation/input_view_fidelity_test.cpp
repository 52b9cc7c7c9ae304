#include "core/evaluation/input_view_fidelity.h"

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>

#include "core/inversion/prepare_photo.h"
#include "geometry/error.h"
#include "geometry/image_io.h"

using namespace meshinv;
using namespace meshinv::evaluation;

namespace {

const std::filesystem::path kPhotos =
    std::filesystem::path(MESHINV_TEST_DATA_DIR) / ".." / ".." / "samples" / "photos";

// A real photo and its mask, pre-processed to the 256² crop as the inversion sees it.
inversion::PreparedPhoto sample_crop() {
  const PhotoAndMask input =
      read_photo_and_mask((kPhotos / "torcs-car4-trb1_0006.png").string(),
                          (kPhotos / "torcs-car4-trb1_0006_mask.png").string());
  return inversion::prepare_photo(input.photo, input.mask);
}

// `image` with every colour mapped through `f`.
template <class F>
Image mapped(const Image& image, F f) {
  Image out = image;
  for (float& v : out.pixels) v = f(v);
  return out;
}

// SSIM straight from its definition: for every pixel inside both masks, the 11 × 11 Gaussian
// window's weights on the pixels inside, normalised, give the local means, variances and
// covariance; no separable filtering.
double brute_force_ssim(const Image& a, const Image& b, const Image& mask) {
  const auto in = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < a.width && y < a.height && mask.at(x, y, 0) >= 0.5f;
  };
  double total = 0;
  int count = 0;
  for (int c = 0; c < 3; ++c) {
    for (int y = 0; y < a.height; ++y) {
      for (int x = 0; x < a.width; ++x) {
        if (!in(x, y)) continue;
        double w = 0, mx = 0, my = 0, xx = 0, yy = 0, xy = 0;
        for (int dy = -kSsimRadius; dy <= kSsimRadius; ++dy) {
          for (int dx = -kSsimRadius; dx <= kSsimRadius; ++dx) {
            if (!in(x + dx, y + dy)) continue;
            const double g = std::exp(-0.5 * (dx * dx + dy * dy) / (kSsimSigma * kSsimSigma));
            const double p = a.at(x + dx, y + dy, c), q = b.at(x + dx, y + dy, c);
            w += g, mx += g * p, my += g * q, xx += g * p * p, yy += g * q * q, xy += g * p * q;
          }
        }
        mx /= w, my /= w;
        const double vx = xx / w - mx * mx, vy = yy / w - my * my, cxy = xy / w - mx * my;
        total += ((2 * mx * my + 1e-4) * (2 * cxy + 9e-4)) /
                 ((mx * mx + my * my + 1e-4) * (vx + vy + 9e-4));
        count += 1;
      }
    }
  }
  return total / count;
}

}  // namespace

TEST_CASE("input-view fidelity of a real photo against itself: infinite PSNR, SSIM 1, no error") {
  const inversion::PreparedPhoto crop = sample_crop();
  const auto f = input_view_fidelity(crop.image, crop.mask, crop.image, crop.mask);
  REQUIRE(f);
  CHECK(f->pixels > 5000);
  CHECK(std::isinf(f->psnr));
  CHECK(f->ssim == doctest::Approx(1.0).epsilon(1e-9));
  CHECK(f->colour_error == 0.0);
}

TEST_CASE("input-view fidelity of a known colour shift: PSNR −20·log10(δ), error δ") {
  const inversion::PreparedPhoto crop = sample_crop();
  constexpr float kDelta = 0.05f;
  // Scaled first so that the shifted colours stay in [0, 1] (no clipping changes the shift).
  const Image photo = mapped(crop.image, [](float v) { return 0.8f * v; });
  const Image render = mapped(photo, [](float v) { return v + kDelta; });
  const auto f = input_view_fidelity(render, crop.mask, photo, crop.mask);
  REQUIRE(f);
  CHECK(f->psnr == doctest::Approx(-20 * std::log10(double(kDelta))).epsilon(1e-4));
  CHECK(f->colour_error == doctest::Approx(kDelta).epsilon(1e-4));
  CHECK((f->render_mean - f->photo_mean).isApprox(Eigen::Vector3d::Constant(kDelta), 1e-4));
  // A shift changes only SSIM's luminance term: high, below 1, and as its definition gives it.
  CHECK(f->ssim < 1.0);
  CHECK(f->ssim > 0.5);
  CHECK(f->ssim == doctest::Approx(brute_force_ssim(render, photo, crop.mask)).epsilon(1e-9));
}

TEST_CASE("input-view fidelity counts only the pixels inside both masks") {
  const inversion::PreparedPhoto crop = sample_crop();
  // The render covers the right half of the picture and equals the photo where the photo's mask
  // meets it; elsewhere (the photo-only left, the render-only background) it is the negative.
  Image render_mask(crop.mask.width, crop.mask.height, 1);
  Image render = mapped(crop.image, [](float v) { return 1.0f - v; });
  for (int y = 0; y < render.height; ++y) {
    for (int x = render.width / 2; x < render.width; ++x) {
      render_mask.at(x, y, 0) = 1;
      if (crop.mask.at(x, y, 0) < 0.5f) continue;
      for (int c = 0; c < 3; ++c) render.at(x, y, c) = crop.image.at(x, y, c);
    }
  }
  const auto f = input_view_fidelity(render, render_mask, crop.image, crop.mask);
  REQUIRE(f);
  CHECK(std::isinf(f->psnr));
  CHECK(f->ssim == doctest::Approx(1.0).epsilon(1e-9));
  CHECK(f->colour_error == 0.0);

  // Masks that do not meet: nothing to compare.
  const Image empty(crop.mask.width, crop.mask.height, 1);
  CHECK_FALSE(input_view_fidelity(render, empty, crop.image, crop.mask));
  const Image small(8, 8, 3);
  CHECK_THROWS_WITH_AS(input_view_fidelity(small, crop.mask, crop.image, crop.mask),
                       doctest::Contains("differ in size"), Error);
}
