// A post-processed mesh with the defaults (and subdivided) opens cleanly in the real MeshLab
// (meshlabserver under Xvfb): the same vertex and face counts come back from its re-save.
// PLY only: Debian's meshlabserver (2020.09) aborts on every OBJ, even a one-triangle file or the
// official template (vcg import_obj.h:640 assertion; Debian #1054006, README).
#include <doctest/doctest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "geometry/mesh_io.h"
#include "geometry/postprocess/postprocess.h"
#include "tests/geometry/postprocess/test_meshes.h"
#include "tests/test_support.h"

using namespace meshinv;

namespace {

// meshlabserver loads `input` and saves it as `output` (with wedge UVs); its log is shown when it
// fails.
void meshlab_resave(const test::ScratchFolder& folder, const std::string& input,
                    const std::string& output) {
  const std::string log = folder.file(output + ".log");
  const std::string command = std::string(MESHINV_XVFB_RUN) + " -a " + MESHINV_MESHLABSERVER +
                              " -i " + folder.file(input) + " -o " + folder.file(output) +
                              " -m wt > " + log + " 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  CAPTURE(text.str());
  REQUIRE(status == 0);
}

}  // namespace

TEST_CASE("meshlabserver opens post-processed meshes with their counts") {
  const test::ScratchFolder folder;
  Mesh mesh = test::split_every_vertex(test::deformed_template(16, 31, test::kUnfoldedAmplitude));
  postprocess::PostprocessOptions options;
  options.subdivision_levels = 1;
  const postprocess::PostprocessReport report = postprocess::postprocess(mesh, options);
  REQUIRE(report.warnings.empty());
  write_textured_mesh(folder.file("mesh.ply"), mesh, Image(8, 8, 3));
  meshlab_resave(folder, "mesh.ply", "resaved.ply");
  const MeshFile resaved = read_mesh(folder.file("resaved.ply"));
  CHECK(resaved.has_wedge_uvs);
  CHECK(resaved.texture_file == "mesh.png");
  CHECK(resaved.mesh.n_vertices() == mesh.n_vertices());
  CHECK(resaved.mesh.n_faces() == mesh.n_faces());
  CHECK(resaved.mesh.n_vertices() == 482 + 1440);
  CHECK(resaved.mesh.n_faces() == 4 * 960);
}
