#include "geometry/mesh_io.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "geometry/error.h"
#include "geometry/mesh_arrays.h"
#include "geometry/template_sphere.h"
#include "tests/test_support.h"

using namespace meshinv;

namespace {

Image small_texture() {
  Image texture(8, 8, 3);
  for (size_t i = 0; i < texture.pixels.size(); ++i) texture.pixels[i] = float(i % 5) / 4.0f;
  return texture;
}

void check_same_mesh(const MeshArrays& a, const MeshArrays& b, bool compare_uvs) {
  REQUIRE(a.vertices.rows() == b.vertices.rows());
  REQUIRE(a.faces.rows() == b.faces.rows());
  CHECK((a.vertices - b.vertices).cwiseAbs().maxCoeff() == 0.0f);
  CHECK(a.faces == b.faces);
  if (!compare_uvs) return;
  for (int f = 0; f < a.faces.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      CHECK(a.uvs.row(a.face_uvs(f, k)) == b.uvs.row(b.face_uvs(f, k)));
    }
  }
}

}  // namespace

TEST_CASE("textured OBJ round-trips through OpenMesh with wedge UVs and its MTL and texture") {
  const test::ScratchFolder folder;
  const Mesh sphere = make_template_sphere(16);
  write_textured_mesh(folder.file("sphere.obj"), sphere, small_texture());
  CHECK(folder.entries() == std::vector<std::string>{"sphere.mtl", "sphere.obj", "sphere.png"});

  const MeshFile back = read_mesh(folder.file("sphere.obj"));
  CHECK(back.has_wedge_uvs);
  CHECK(back.texture_file == "sphere.png");
  check_same_mesh(extract_mesh_arrays(sphere), extract_mesh_arrays(back.mesh), true);
  std::ifstream mtl(folder.file("sphere.mtl"));
  const std::string text((std::istreambuf_iterator<char>(mtl)), std::istreambuf_iterator<char>());
  CHECK(text.find("map_Kd sphere.png") != std::string::npos);
  const Image texture = read_image(folder.file("sphere.png"));
  CHECK(texture.width == 8);
}

TEST_CASE("textured PLY round-trips with wedge UVs and its texture reference") {
  const test::ScratchFolder folder;
  const Mesh sphere = make_template_sphere(31);
  write_textured_mesh(folder.file("sphere.ply"), sphere, small_texture());
  CHECK(folder.entries() == std::vector<std::string>{"sphere.ply", "sphere.png"});
  const MeshFile back = read_mesh(folder.file("sphere.ply"));
  CHECK(back.has_wedge_uvs);
  CHECK(back.texture_file == "sphere.png");
  check_same_mesh(extract_mesh_arrays(sphere), extract_mesh_arrays(back.mesh), true);
}

TEST_CASE("a real quad-dominant OBJ is triangulated with every corner UV kept") {
  const MeshFile chicken = read_mesh(test::data_path("real/chicken/chicken.obj"));
  CHECK(chicken.has_wedge_uvs);
  CHECK(chicken.texture_file == "chicken.jpg");
  const MeshArrays m = extract_mesh_arrays(chicken.mesh);
  CHECK(m.vertices.rows() == 1433);
  CHECK(m.faces.rows() == 1350 * 2 + 24);
  CHECK(m.uvs.allFinite());
  CHECK(m.uvs.minCoeff() >= 0.0f);
  CHECK(m.uvs.maxCoeff() <= 1.0f);
}

TEST_CASE("ASCII PLY polygons are read as triangle fans") {
  const test::ScratchFolder folder;
  std::ofstream(folder.file("quad.ply"))
      << "ply\nformat ascii 1.0\ncomment made by hand\nelement vertex 4\nproperty double x\n"
         "property double y\nproperty double z\nproperty uchar red\nelement face 1\n"
         "property list uchar int vertex_indices\nend_header\n"
         "0 0 0 9\n1 0 0 9\n1 1 0 9\n0 1 0 9\n4 0 1 2 3\n";
  const MeshFile quad = read_mesh(folder.file("quad.ply"));
  CHECK(quad.mesh.n_vertices() == 4);
  CHECK(quad.mesh.n_faces() == 2);
  CHECK_FALSE(quad.has_wedge_uvs);
}

TEST_CASE("bad mesh paths give errors and leave nothing half-written") {
  const test::ScratchFolder folder;
  const Mesh sphere = make_template_sphere(16);
  CHECK_THROWS_AS(write_textured_mesh(folder.file("sphere.stl"), sphere, small_texture()), Error);
  CHECK_THROWS_AS(write_textured_mesh(folder.file("none/sphere.obj"), sphere, small_texture()),
                  Error);
  // A texture that cannot be written (empty) aborts before anything lands.
  CHECK_THROWS_AS(write_textured_mesh(folder.file("sphere.obj"), sphere, Image()), Error);
  CHECK(folder.entries().empty());
  CHECK_THROWS_AS(read_mesh(folder.file("missing.obj")), Error);
  std::ofstream(folder.file("garbage.ply")) << "not a mesh at all";
  CHECK_THROWS_AS(read_mesh(folder.file("garbage.ply")), Error);
  // A truncated binary PLY is reported, not read past its end.
  write_textured_mesh(folder.file("cut.ply"), sphere, small_texture());
  std::filesystem::resize_file(folder.file("cut.ply"), 2000);
  CHECK_THROWS_AS(read_mesh(folder.file("cut.ply")), Error);
}
