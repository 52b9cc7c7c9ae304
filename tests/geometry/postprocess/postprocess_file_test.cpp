#include "geometry/postprocess/postprocess_file.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "geometry/error.h"
#include "geometry/image_io.h"
#include "geometry/mesh_io.h"
#include "geometry/template_sphere.h"
#include "tests/geometry/postprocess/test_meshes.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::postprocess;

TEST_CASE("postprocessing a file welds, subdivides and writes the mesh and the report") {
  test::ScratchFolder folder;
  const Mesh soup =
      test::split_every_vertex(test::deformed_template(16, 3, test::kUnfoldedAmplitude));
  write_textured_mesh(folder.file("soup.obj"), soup, Image(8, 8, 3));
  PostprocessOptions options;
  options.subdivision_levels = 1;
  const PostprocessReport report = postprocess_file(
      {folder.file("soup.obj"), folder.file("out.ply"), std::nullopt, folder.file("r.json")},
      options);
  CHECK(report.weld.merged_vertices > 0);
  CHECK(report.output.closed);
  REQUIRE(report.input_file);
  CHECK(report.input_file->triangles == int(soup.n_faces()));
  const MeshFile written = read_mesh(folder.file("out.ply"));
  CHECK(int(written.mesh.n_faces()) == report.output.faces);
  std::ifstream json(folder.file("r.json"));
  std::stringstream text;
  text << json.rdbuf();
  CHECK(text.str() == postprocess_report_json(report, options) + "\n");
}

TEST_CASE("a report that cannot be written leaves no mesh; input problems name the input") {
  test::ScratchFolder folder;
  write_textured_mesh(folder.file("in.obj"), make_template_sphere(16), Image(4, 4, 3));
  CHECK_THROWS_AS(postprocess_file({folder.file("in.obj"), folder.file("out.obj"), std::nullopt,
                                    folder.file("no/such/r.json")},
                                   PostprocessOptions{}),
                  Error);
  CHECK_FALSE(std::filesystem::exists(folder.file("out.obj")));

  const std::string plain = folder.file("plain.obj");
  std::ofstream(plain) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  CHECK_THROWS_WITH_AS(
      postprocess_file({plain, folder.file("out.obj"), std::nullopt, std::nullopt}, {}),
      (plain + ": has no texture coordinates (wedge UVs)").c_str(), Error);
}
