// The UV checker texture (geometry/uv_checker.h): hue along u continuous across the seam,
// brightness rising from south to north, alternating cells.
#include "geometry/uv_checker.h"

#include <doctest/doctest.h>

#include <cmath>

using namespace meshinv;

namespace {

float brightness(const Image& image, int x, int y) {
  return image.at(x, y, 0) + image.at(x, y, 1) + image.at(x, y, 2);
}

}  // namespace

TEST_CASE("uv checker: size, seam continuity, north brighter than south, checker cells") {
  const int size = 64;
  const Image image = make_uv_checker(size);
  REQUIRE(image.width == size);
  REQUIRE(image.height == size);
  REQUIRE(image.channels == 3);
  for (int y = 0; y < size; ++y) {
    for (int c = 0; c < 3; ++c) {
      // The hue wraps, so the first and last columns (cells of opposite shading) have nearly
      // the same colour once the brightness is divided out.
      const float left = image.at(0, y, c) / brightness(image, 0, y);
      const float right = image.at(size - 1, y, c) / brightness(image, size - 1, y);
      CHECK(std::fabs(left - right) < 0.05f);
    }
  }
  // Row 0 is north (v = 1): brighter than row 59 (16 cells of 4 pixels: cells 15 and 1, the same
  // shading).
  for (int x = 0; x < size; ++x) CHECK(brightness(image, x, 0) > brightness(image, x, 59));
  // Neighbouring cells along u differ in shading: pixels 1 and 5 of a row are in cells 0 and 1.
  CHECK(brightness(image, 1, 30) / brightness(image, 5, 30) < 0.8f);
}
