#include "geometry/image_io.h"

#include <doctest/doctest.h>

#include <fstream>

#include "geometry/error.h"
#include "tests/test_support.h"

using namespace meshinv;

namespace {

Image gradient_image(int w, int h, int c) {
  Image image(w, h, c);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      // Smooth, so that JPEG's error stays small; 8-bit exact values for PNG and TIFF.
      for (int k = 0; k < c; ++k)
        image.at(x, y, k) = float((x * 4 + y * 3 + k * 20) % 256) / 255.0f;
    }
  }
  return image;
}

// The message of the meshinv::Error `f` throws.
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("images round-trip through PNG, TIFF and EXR and approximately through JPEG") {
  const test::ScratchFolder folder;
  const Image image = gradient_image(37, 21, 3);
  for (const char* ext : {".png", ".tif", ".exr", ".jpg"}) {
    const std::string path = folder.file(std::string("image") + ext);
    write_image(path, image);
    const Image back = read_image(path);
    REQUIRE(back.width == 37);
    REQUIRE(back.height == 21);
    REQUIRE(back.channels == 3);
    float max_error = 0;
    for (size_t i = 0; i < image.pixels.size(); ++i) {
      max_error = std::max(max_error, std::abs(back.pixels[i] - image.pixels[i]));
    }
    const bool lossy = std::string(ext) == ".jpg";
    const float half_float_step = 1e-3f;
    CHECK(max_error <= (lossy ? 0.1f : half_float_step));
  }
}

TEST_CASE("photo masks come from a mask file or the photo's alpha channel") {
  const test::ScratchFolder folder;
  Image rgba = gradient_image(16, 12, 4);
  Image mask(16, 12, 1);
  for (int y = 0; y < 12; ++y) {
    for (int x = 0; x < 16; ++x) {
      const bool inside = x > 4 && x < 11 && y > 3 && y < 9;
      rgba.at(x, y, 3) = inside ? 1.0f : 0.0f;
      mask.at(x, y, 0) = inside ? 1.0f : 0.0f;
    }
  }
  write_image(folder.file("photo.png"), rgba);
  write_image(folder.file("mask.png"), mask);

  const PhotoAndMask from_alpha = read_photo_and_mask(folder.file("photo.png"), std::nullopt);
  const PhotoAndMask from_file =
      read_photo_and_mask(folder.file("photo.png"), folder.file("mask.png"));
  CHECK(from_alpha.photo.channels == 3);
  CHECK(from_alpha.mask.channels == 1);
  CHECK(from_alpha.mask.pixels == from_file.mask.pixels);
  CHECK(from_file.mask.at(6, 5, 0) == 1.0f);
  CHECK(from_file.mask.at(0, 0, 0) == 0.0f);
}

TEST_CASE("bad images and masks give errors that name the file") {
  const test::ScratchFolder folder;
  const std::string missing = folder.file("missing.png");
  CHECK(error_of([&] { read_image(missing); }).find(missing) != std::string::npos);

  const std::string not_image = folder.file("notes.png");
  std::ofstream(not_image) << "this is not a PNG";
  CHECK(error_of([&] { read_image(not_image); }).find(not_image) != std::string::npos);

  write_image(folder.file("photo.png"), gradient_image(16, 12, 3));
  write_image(folder.file("small_mask.png"), Image(8, 6, 1));
  const std::string mismatch = error_of(
      [&] { read_photo_and_mask(folder.file("photo.png"), folder.file("small_mask.png")); });
  CHECK(mismatch.find("small_mask.png") != std::string::npos);
  CHECK(mismatch.find("16x12") != std::string::npos);

  write_image(folder.file("empty_mask.png"), Image(16, 12, 1));
  CHECK(error_of([&] {
          read_photo_and_mask(folder.file("photo.png"), folder.file("empty_mask.png"));
        }).find("empty") != std::string::npos);
  CHECK(error_of([&] {
          read_photo_and_mask(folder.file("photo.png"), std::nullopt);
        }).find("no alpha channel") != std::string::npos);
}

TEST_CASE("a failed image write leaves no file behind") {
  const test::ScratchFolder folder;
  CHECK_THROWS_AS(write_image(folder.file("image.unknownformat"), gradient_image(4, 4, 3)), Error);
  CHECK_THROWS_AS(write_image(folder.file("no/such/folder/image.png"), gradient_image(4, 4, 3)),
                  Error);
  CHECK(folder.entries().empty());
}

TEST_CASE("a mask of fewer than kMinMaskPixels foreground pixels is refused naming the file") {
  const test::ScratchFolder folder;
  write_image(folder.file("photo.png"), gradient_image(16, 12, 3));
  Image mask(16, 12, 1);
  mask.at(7, 5, 0) = 1.0f;  // R20: a 1-pixel mask
  write_image(folder.file("dot_mask.png"), mask);
  CHECK(error_of([&] {
          read_photo_and_mask(folder.file("photo.png"), folder.file("dot_mask.png"));
        }).find("dot_mask.png: mask has only 1 foreground pixels") != std::string::npos);
  for (int x = 0; x < 4; ++x) {
    for (int y = 0; y < 4; ++y) mask.at(x + 2, y + 2, 0) = 1.0f;
  }
  write_image(folder.file("blob_mask.png"), mask);
  CHECK(read_photo_and_mask(folder.file("photo.png"), folder.file("blob_mask.png")).mask.width ==
        16);
}
