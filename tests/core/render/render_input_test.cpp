#include "core/render/render_input.h"

#include <doctest/doctest.h>

#include <fstream>

#include "geometry/error.h"
#include "geometry/image_io.h"
#include "geometry/mesh_io.h"
#include "geometry/template_sphere.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::render;

TEST_CASE(
    "render input is the mesh file's arrays and texture, fitted into the unit ball if asked") {
  test::ScratchFolder folder;
  Mesh mesh = make_template_sphere(16);
  for (const auto vertex : mesh.vertices()) mesh.set_point(vertex, mesh.point(vertex) * 3.0f);
  Image texture(4, 4, 3);
  for (float& value : texture.pixels) value = 0.75f;
  write_textured_mesh(folder.file("big.obj"), mesh, texture);
  std::vector<std::string> warnings;
  const auto warn = [&](const std::string& warning) { warnings.push_back(warning); };

  const RenderInput as_is = read_render_input(folder.file("big.obj"), std::nullopt, false, warn);
  CHECK(as_is.mesh.vertices.rowwise().norm().maxCoeff() > 2.5f);
  CHECK(as_is.texture.values.maxCoeff() == doctest::Approx(0.5f).epsilon(0.01));  // 2·0.75 − 1
  const RenderInput fitted = read_render_input(folder.file("big.obj"), std::nullopt, true, warn);
  CHECK(fitted.mesh.vertices.rowwise().norm().maxCoeff() == doctest::Approx(1.0f));
  CHECK(warnings.empty());

  write_textured_mesh(folder.file("other.obj"), mesh, texture);
  Image black(4, 4, 3);
  write_image(folder.file("black.png"), black);
  const RenderInput retextured =
      read_render_input(folder.file("other.obj"), folder.file("black.png"), false, warn);
  CHECK(retextured.texture.values.maxCoeff() == doctest::Approx(-1.0f));
}

TEST_CASE("a mesh without texture coordinates is refused by its file") {
  test::ScratchFolder folder;
  const std::string path = folder.file("plain.obj");
  {
    std::ofstream out(path);
    out << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  }
  CHECK_THROWS_WITH_AS(read_render_input(path, std::nullopt, false, [](const std::string&) {}),
                       (path + ": has no texture coordinates to render with").c_str(), Error);
}
