#include "core/segment/photo_segmentation.h"

#include <doctest/doctest.h>

#include <cmath>

#include "geometry/error.h"
#include "tests/core/segment/red_segmenter.h"
#include "tests/test_support.h"

using namespace meshinv;

namespace {

// The known-output segmenter (red_segmenter.h): the photo's red channel draws the mask, and the
// stage (resizing both ways, threshold, components, warnings) is what is tested.
std::string write_red_model(const test::ScratchFolder& folder) {
  return test::write_red_segmenter(folder);
}

struct Disc {
  double x, y, radius;
};

// width × height RGB photo, red inside the discs, grey-blue elsewhere (no red).
Image photo_with(int width, int height, const std::vector<Disc>& discs) {
  Image photo(width, height, 3);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      bool inside = false;
      for (const Disc& d : discs) inside |= std::hypot(x + 0.5 - d.x, y + 0.5 - d.y) < d.radius;
      photo.at(x, y, 0) = inside ? 1.0f : 0.0f;
      photo.at(x, y, 1) = 0.4f;
      photo.at(x, y, 2) = 0.6f;
    }
  }
  return photo;
}

double iou_with_disc(const Image& mask, const Disc& d) {
  int64_t both = 0, either = 0;
  for (int y = 0; y < mask.height; ++y) {
    for (int x = 0; x < mask.width; ++x) {
      const bool a = mask.at(x, y, 0) > 0.5f;
      const bool b = std::hypot(x + 0.5 - d.x, y + 0.5 - d.y) < d.radius;
      both += a && b;
      either += a || b;
    }
  }
  return double(both) / double(either);
}

}  // namespace

TEST_CASE(
    "photo segmentation keeps the largest object at the photo's size, warning when doubtful") {
  const test::ScratchFolder folder;
  segment::PhotoSegmenter segmenter(write_red_model(folder));

  // A large disc and a small one (under a quarter of its size): the large one, no warning.
  const Disc big{90, 70, 40}, small{170, 20, 12};
  segment::PhotoSegmentation result =
      segmenter.segment(photo_with(200, 150, {big, small}), "two.png");
  CHECK(result.mask.width == 200);
  CHECK(result.mask.height == 150);
  CHECK(result.probability.channels == 1);
  CHECK(result.components == 2);
  CHECK(iou_with_disc(result.mask, big) > 0.95);
  CHECK(result.object_fraction == doctest::Approx(M_PI * 40 * 40 / (200 * 150)).epsilon(0.05));
  CHECK(result.border_fraction == 0.0);
  CHECK(result.warnings.empty());

  // Two discs of about the same size: kept the larger, and said so.
  result = segmenter.segment(photo_with(200, 150, {{55, 75, 35}, {150, 75, 30}}), "pair.png");
  CHECK(result.components == 2);
  REQUIRE(result.warnings.size() == 1);
  CHECK(result.warnings[0].find("splits into 2 large pieces") != std::string::npos);
  CHECK(iou_with_disc(result.mask, {55, 75, 35}) > 0.95);

  // Everything red: the object fills the frame, which is suspicious.
  result = segmenter.segment(photo_with(120, 90, {{60, 45, 500}}), "full.png");
  CHECK(result.object_fraction == 1.0);
  REQUIRE(result.warnings.size() == 1);
  CHECK(result.warnings[0].find("touches 100 % of the photo's border") != std::string::npos);

  // A photo much larger than the network: resized down and the mask back up.
  const Disc wide{700, 300, 200};
  result = segmenter.segment(photo_with(1500, 700, {wide}), "wide.png");
  CHECK(result.mask.width == 1500);
  CHECK(iou_with_disc(result.mask, wide) > 0.95);  // the network sees it at 64² here
  // A higher threshold shrinks nothing here (the map is nearly 0 or 1), but it is applied.
  segment::SegmentationOptions strict;
  strict.threshold = 0.9f;
  CHECK(segmenter.segment(photo_with(200, 150, {big}), "big.png", strict).components == 1);
}

TEST_CASE("photo segmentation refuses photos without an object, too small, or not in colour") {
  const test::ScratchFolder folder;
  segment::PhotoSegmenter segmenter(write_red_model(folder));
  CHECK_THROWS_WITH_AS(segmenter.segment(photo_with(200, 150, {}), "empty.png"),
                       doctest::Contains("empty.png: no object found: 0 pixels above"), Error);
  // A 3-pixel speck is not an object either.
  CHECK_THROWS_WITH_AS(segmenter.segment(photo_with(200, 150, {{100, 75, 1.2}}), "speck.png"),
                       doctest::Contains("no object found"), Error);
  CHECK_THROWS_WITH_AS(segmenter.segment(photo_with(63, 200, {{30, 100, 20}}), "thin.png"),
                       doctest::Contains("thin.png: photo of 63x200 pixels is too small to "
                                         "segment: at least 64 pixels a side"),
                       Error);
  CHECK_THROWS_WITH_AS(segmenter.segment(Image(100, 100, 1), "grey.png"),
                       doctest::Contains("grey.png: not an RGB photo (1 channel(s))"), Error);
  segment::SegmentationOptions bad;
  bad.threshold = 1.0f;
  CHECK_THROWS_WITH_AS(segmenter.segment(photo_with(100, 100, {{50, 50, 20}}), "p.png", bad),
                       doctest::Contains("not in (0, 1)"), Error);
}
