// Our PLY output opens in the real MeshLab (meshlabserver under Xvfb), which keeps its wedge UVs
// and texture reference when it saves it again.
#include <doctest/doctest.h>

#include <cstdlib>

#include "geometry/mesh_arrays.h"
#include "geometry/mesh_io.h"
#include "geometry/template_sphere.h"
#include "tests/test_support.h"

using namespace meshinv;

TEST_CASE("meshlabserver loads our textured PLY and saves the same mesh and wedge UVs") {
  const test::ScratchFolder folder;
  const Mesh sphere = make_template_sphere(16);
  Image texture(16, 16, 3);
  write_textured_mesh(folder.file("sphere.ply"), sphere, texture);

  const std::string command = std::string(MESHINV_XVFB_RUN) + " -a " + MESHINV_MESHLABSERVER +
                              " -i " + folder.file("sphere.ply") + " -o " +
                              folder.file("resaved.ply") + " -m wt sa > " +
                              folder.file("meshlab.log") + " 2>&1";
  REQUIRE(std::system(command.c_str()) == 0);

  const MeshFile resaved = read_mesh(folder.file("resaved.ply"));
  CHECK(resaved.has_wedge_uvs);
  CHECK(resaved.texture_file == "sphere.png");
  const MeshArrays a = extract_mesh_arrays(sphere), b = extract_mesh_arrays(resaved.mesh);
  REQUIRE(a.vertices.rows() == b.vertices.rows());
  REQUIRE(a.faces.rows() == b.faces.rows());
  // MeshLab writes ASCII with 7 significant digits.
  CHECK((a.vertices - b.vertices).cwiseAbs().maxCoeff() < 1e-6f);
  CHECK(a.faces == b.faces);
  float uv_error = 0;
  for (int f = 0; f < a.faces.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      uv_error = std::max(
          uv_error,
          (a.uvs.row(a.face_uvs(f, k)) - b.uvs.row(b.face_uvs(f, k))).cwiseAbs().maxCoeff());
    }
  }
  CHECK(uv_error < 1e-6f);
}
