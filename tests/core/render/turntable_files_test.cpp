#include "core/render/turntable_files.h"

#include <doctest/doctest.h>

#include "geometry/image_io.h"
#include "geometry/template_sphere.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::render;

TEST_CASE("turntable files are one PNG per azimuth beside the contact sheet") {
  const MeshArrays sphere = extract_mesh_arrays(make_template_sphere(16));
  PlanarMap texture(3, 8, 8);
  texture.values.setConstant(0.2f);
  RenderSettings settings;
  settings.width = settings.height = 16;
  test::ScratchFolder folder;
  write_turntable_files(sphere, texture, settings, 3, folder.file("spin.png"));
  CHECK(folder.entries() ==
        std::vector<std::string>{"spin.png", "spin_000.png", "spin_120.png", "spin_240.png"});
  const Image sheet = read_image(folder.file("spin.png"));
  const Image view = read_image(folder.file("spin_120.png"));
  CHECK(view.width == 16);
  CHECK(sheet.width > 3 * view.width);  // one row of three views
  CHECK(sheet.height < 2 * view.height + 16);
}
