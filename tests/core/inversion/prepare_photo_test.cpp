#include "core/inversion/prepare_photo.h"

#include <doctest/doctest.h>

#include "geometry/camera_json.h"
#include "geometry/error.h"
#include "geometry/image_io.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::inversion;

namespace {

// A `width` × `height` photo (red) with a rectangular mask over columns [x0, x1), rows [y0, y1).
struct Input {
  Image photo, mask;
};
Input rectangle(int width, int height, int x0, int y0, int x1, int y1) {
  Input input{Image(width, height, 3), Image(width, height, 1)};
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const bool inside = x >= x0 && x < x1 && y >= y0 && y < y1;
      input.mask.at(x, y, 0) = inside ? 1.0f : 0.0f;
      input.photo.at(x, y, 0) = 1.0f;
    }
  }
  return input;
}

}  // namespace

TEST_CASE("prepare_photo crops the padded square box of the mask and resizes it") {
  // A 100 × 50 box: padded by 5 and 2.5 pixels, the square side is 111 (the width + 1).
  const Input input = rectangle(400, 300, 100, 120, 200, 170);
  const PreparedPhoto prepared = prepare_photo(input.photo, input.mask, 64);
  CHECK(prepared.crop.side == doctest::Approx(110.0));
  CHECK(prepared.crop.x0 == doctest::Approx(95.0));
  CHECK(prepared.crop.y0 + 0.5 * prepared.crop.side == doctest::Approx(145.0));
  REQUIRE(prepared.image.width == 64);
  REQUIRE(prepared.mask.height == 64);
  // The box spans 100/110 of the width, centred; it fills the mask horizontally but for ~3 px.
  int row_count = 0;
  for (int x = 0; x < 64; ++x) row_count += prepared.mask.at(x, 32, 0) > 0 ? 1 : 0;
  CHECK(std::abs(row_count - 64 * 100 / 110) <= 2);
  CHECK(prepared.mask.at(0, 32, 0) == 0.0f);
  CHECK(prepared.mask.at(32, 5, 0) == 0.0f);  // above the box: background
  // Photo pixels come from the (red) photo inside the frame.
  CHECK(prepared.image.at(32, 32, 0) == doctest::Approx(1.0f));
  CHECK(prepared.image.at(32, 32, 1) == doctest::Approx(0.0f));
}

TEST_CASE("prepare_photo fills outside the photo with white and leaves the mask background") {
  const Input input = rectangle(64, 64, 0, 0, 20, 64);  // touches three borders
  const PreparedPhoto prepared = prepare_photo(input.photo, input.mask, 32);
  CHECK(prepared.crop.x0 < 0);
  CHECK(prepared.image.at(0, 16, 1) == 1.0f);  // white fill left of the photo
  CHECK(prepared.mask.at(0, 16, 0) == 0.0f);
}

TEST_CASE("camera_in_crop maps photo NDC to crop NDC") {
  const Input input = rectangle(128, 128, 30, 50, 70, 80);
  const PreparedPhoto prepared = prepare_photo(input.photo, input.mask, 256);
  WeakPerspectiveCamera<float> camera;
  camera.scale = 0.5f;
  camera.tx = 0.1f;
  camera.ty = -0.2f;
  const WeakPerspectiveCamera<float> crop = camera_in_crop(camera, prepared);
  // A point projected with the photo camera lands at the same photo pixel as with the crop camera
  // mapped back through the crop.
  VerticesT<float> point(1, 3);
  point << 0.3f, -0.4f, 0.2f;
  const auto photo_ndc = project(camera, point), crop_ndc = project(crop, point);
  const double photo_col = (photo_ndc(0, 0) * 128 + 127) / 2;
  const double crop_col = (crop_ndc(0, 0) * 256 + 255) / 2;
  const double photo_row = (127 - photo_ndc(0, 1) * 128) / 2;
  const double crop_row = (255 - crop_ndc(0, 1) * 256) / 2;
  const double step = prepared.crop.side / 256;
  CHECK(prepared.crop.x0 + (crop_col + 0.5) * step - 0.5 == doctest::Approx(photo_col));
  CHECK(prepared.crop.y0 + (crop_row + 0.5) * step - 0.5 == doctest::Approx(photo_row));
  // A wide photo keeps the camera isotropic: its NDC is the centred square (photo_window), and
  // the round trip is exact.
  const Input wide = rectangle(100, 50, 10, 10, 20, 20);
  const PreparedPhoto wide_prepared = prepare_photo(wide.photo, wide.mask);
  const WeakPerspectiveCamera<float> wide_crop = camera_in_crop(camera, wide_prepared);
  CHECK(wide_crop.scale == doctest::Approx(camera.scale * 50 / wide_prepared.crop.side));
  CHECK((camera_in_photo(wide_crop, wide_prepared).to_vector() - camera.to_vector())
            .cwiseAbs()
            .maxCoeff() < 1e-6f);
}

TEST_CASE("camera_in_photo maps a crop camera back to the photo: known values") {
  // A 100 × 100 photo cropped at (10, 20), side 50: photo NDC → crop NDC is x' = 2x + 0.6,
  // y' = 2y − 0.2 (camera_in_crop's a = 2, bx = 0.6, by = −0.2).
  PreparedPhoto prepared;
  prepared.photo_width = prepared.photo_height = 100;
  prepared.crop = {10, 20, 50};
  WeakPerspectiveCamera<float> crop;
  crop.scale = 1.0f;
  crop.tx = 1.0f;
  crop.ty = 0.0f;
  crop.quaternion = {0.5f, 0.5f, -0.5f, 0.5f};
  const WeakPerspectiveCamera<float> photo = camera_in_photo(crop, prepared);
  CHECK(photo.scale == doctest::Approx(0.5));
  CHECK(photo.tx == doctest::Approx(0.2));     // (1 − 0.6) / 2
  CHECK(photo.ty == doctest::Approx(-0.1));    // (0 + (−0.2)) / 2
  CHECK(photo.quaternion == crop.quaternion);  // the rotation is the same in both frames
  // 120 × 100: the photo's NDC spans the centred columns [10, 110), so bx = 1 and tx = 0.
  prepared.photo_width = 120;
  const WeakPerspectiveCamera<float> wide = camera_in_photo(crop, prepared);
  CHECK(wide.scale == doctest::Approx(0.5));
  CHECK(wide.tx == doctest::Approx(0.0));
  CHECK(wide.ty == doctest::Approx(-0.1));
}

TEST_CASE("camera_in_photo undoes camera_in_crop on a sample photo and its dataset camera") {
  const std::string photos = test::data_path("../../samples/photos/");
  const PreparedPhoto prepared =
      prepare_photo(read_image(photos + "torcs-car4-trb1_0006.png"),
                    read_image(photos + "torcs-car4-trb1_0006_mask.png"));
  const WeakPerspectiveCamera<float> camera =
      read_camera_json(photos + "torcs-car4-trb1_0006_camera.json");
  const WeakPerspectiveCamera<float> crop = camera_in_crop(camera, prepared);
  CHECK(std::abs(crop.scale - camera.scale) > 0.05f);  // the crop is a real zoom
  const WeakPerspectiveCamera<float> back = camera_in_photo(crop, prepared);
  CHECK((back.to_vector() - camera.to_vector()).cwiseAbs().maxCoeff() < 1e-6f);
  // And the other way: a crop camera through the photo and back.
  CHECK((camera_in_crop(camera_in_photo(crop, prepared), prepared).to_vector() - crop.to_vector())
            .cwiseAbs()
            .maxCoeff() < 1e-6f);
}

TEST_CASE("prepare_photo rejects empty and full-frame masks and mismatched sizes") {
  const Input empty = rectangle(32, 32, 0, 0, 0, 0);
  CHECK_THROWS_WITH_AS(prepare_photo(empty.photo, empty.mask), doctest::Contains("no foreground"),
                       Error);
  const Input full = rectangle(32, 32, 0, 0, 32, 32);
  CHECK_THROWS_WITH_AS(prepare_photo(full.photo, full.mask), doctest::Contains("whole frame"),
                       Error);
  const Input small = rectangle(32, 32, 4, 4, 10, 10);
  CHECK_THROWS_WITH_AS(prepare_photo(small.photo, Image(31, 32, 1)), doctest::Contains("same size"),
                       Error);
}
