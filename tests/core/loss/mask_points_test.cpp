#include "core/loss/mask_points.h"

#include <doctest/doctest.h>

#include "geometry/error.h"

using namespace meshinv;
using namespace meshinv::loss;

TEST_CASE("mask points: pixel corners in row-major order above the threshold") {
  Image mask(8, 4, 1);
  mask.at(0, 0, 0) = 1.0f;
  mask.at(5, 1, 0) = 0.95f;
  mask.at(3, 3, 0) = 1.0f;
  mask.at(2, 2, 0) = 0.9f;  // not above 0.9
  const MaskPoints points = mask_points(mask);
  REQUIRE(points.positions.rows() == 3);
  CHECK(points.pixels == std::vector<int>{0, 1 * 8 + 5, 3 * 8 + 3});
  // x = col/(W/2) − 1, y = −(row/(H/2) − 1).
  CHECK(points.positions(0, 0) == -1.0);
  CHECK(points.positions(0, 1) == 1.0);
  CHECK(points.positions(1, 0) == doctest::Approx(5 / 4.0 - 1));
  CHECK(points.positions(1, 1) == doctest::Approx(-(1 / 2.0 - 1)));
  CHECK(points.positions(2, 0) == doctest::Approx(3 / 4.0 - 1));
  CHECK(points.positions(2, 1) == doctest::Approx(-(3 / 2.0 - 1)));
  CHECK(mask_points(Image(5, 5, 1)).positions.rows() == 0);
}

TEST_CASE("pooled mask: average over cells thresholded at one half") {
  Image mask(8, 4, 1);
  // Cell (0, 0): 2 of 4 pixels (mean 0.5: foreground); cell (1, 0): 1 of 4 (background).
  mask.at(0, 0, 0) = mask.at(1, 1, 0) = 1.0f;
  mask.at(2, 0, 0) = 1.0f;
  // Cell (3, 1): all four.
  for (int y = 2; y < 4; ++y)
    for (int x = 6; x < 8; ++x) mask.at(x, y, 0) = 1.0f;
  const Image pooled = pooled_mask(mask, 2);
  REQUIRE(pooled.width == 4);
  REQUIRE(pooled.height == 2);
  CHECK(pooled.at(0, 0, 0) == 1.0f);
  CHECK(pooled.at(1, 0, 0) == 0.0f);
  CHECK(pooled.at(3, 1, 0) == 1.0f);
  CHECK(pooled.at(2, 1, 0) == 0.0f);
  CHECK(pooled_mask(Image(9, 9, 1), 4).width == 2);  // floor, as avg_pool2d
  CHECK_THROWS_AS(pooled_mask(mask, 0), Error);
  CHECK_THROWS_AS(pooled_mask(mask, 5), Error);
}
