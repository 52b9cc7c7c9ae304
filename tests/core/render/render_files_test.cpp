#include "core/render/render_files.h"

#include <doctest/doctest.h>

#include <filesystem>

#include "geometry/error.h"
#include "geometry/image_io.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::render;

namespace {

// A 2 × 1 render: the left pixel covered in colour (−1, 0, 1), the right one empty.
RenderResult two_pixel_render() {
  RenderResult result;
  result.image = Image(2, 1, 3);
  result.image.pixels = {-1.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f};
  result.hard_mask = Image(2, 1, 1);
  result.hard_mask.pixels = {1.0f, 0.0f};
  result.soft_mask = Image(2, 1, 1);
  result.soft_mask.pixels = {0.8f, 0.2f};
  return result;
}

}  // namespace

TEST_CASE("the RGBA picture of a render maps colour x to x/2 + 1/2 and takes alpha from the mask") {
  const Image picture = rgba_picture(two_pixel_render());
  CHECK(picture.channels == 4);
  CHECK(picture.pixels == std::vector<float>{0.0f, 0.5f, 1.0f, 1.0f, 0.5f, 0.5f, 0.5f, 0.0f});
}

TEST_CASE("render files are the picture and the masks asked for, all of them or none") {
  test::ScratchFolder folder;
  const RenderResult result = two_pixel_render();
  write_render_files(result, {folder.file("view.png"), folder.file("mask.png"), std::nullopt});
  CHECK(folder.entries() == std::vector<std::string>{"mask.png", "view.png"});
  CHECK(read_image(folder.file("view.png")).channels == 4);
  CHECK(read_image(folder.file("mask.png")).pixels == result.hard_mask.pixels);

  // A soft mask that cannot be written leaves neither of the others behind.
  test::ScratchFolder empty;
  CHECK_THROWS_AS(write_render_files(result, {empty.file("view.png"), std::nullopt,
                                              empty.file("missing/soft.png")}),
                  Error);
  CHECK(empty.entries().empty());
}
