#include "geometry/postprocess/postprocess.h"

#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "geometry/error.h"
#include "geometry/mesh_arrays.h"
#include "geometry/npy.h"
#include "geometry/template_sphere.h"
#include "tests/geometry/postprocess/test_meshes.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::postprocess;

TEST_CASE("post-processing the template with the defaults changes nothing and warns of nothing") {
  const Mesh sphere = make_template_sphere(16);
  Mesh mesh = sphere;
  const PostprocessReport report = postprocess::postprocess(mesh, PostprocessOptions());
  CHECK(report.warnings.empty());
  CHECK(report.input.closed);
  CHECK(report.output.closed);
  CHECK(report.output.outward_oriented);
  CHECK(report.weld.merged_vertices == 0);
  CHECK(extract_mesh_arrays(mesh).vertices == extract_mesh_arrays(sphere).vertices);
  CHECK(extract_mesh_arrays(mesh).faces == extract_mesh_arrays(sphere).faces);
}

TEST_CASE("post-processing a split deformed template welds and subdivides it") {
  const Mesh deformed = test::deformed_template(16, 21, test::kUnfoldedAmplitude);
  Mesh mesh = test::split_every_vertex(deformed);
  PostprocessOptions options;
  options.subdivision_levels = 1;
  const PostprocessReport report = postprocess::postprocess(mesh, options);
  CHECK_FALSE(report.input.closed);
  CHECK(report.input.components == int(deformed.n_faces()));
  CHECK(report.weld.merged_vertices == int(3 * deformed.n_faces() - deformed.n_vertices()));
  CHECK(report.output.closed);
  CHECK(report.output.two_manifold);
  CHECK(report.output.outward_oriented);
  CHECK(report.output.faces == 4 * int(deformed.n_faces()));
  CHECK(report.output.euler_characteristic == 2);
  CHECK(report.warnings.empty());

  // With √3 and two levels, and without welding: the soup stays open.
  Mesh soup = test::split_every_vertex(deformed);
  options.weld = false;
  options.scheme = SubdivisionScheme::sqrt3;
  options.subdivision_levels = 2;
  const PostprocessReport unwelded = postprocess::postprocess(soup, options);
  CHECK(unwelded.output.faces == 9 * int(deformed.n_faces()));
  CHECK_FALSE(unwelded.output.closed);
  REQUIRE_FALSE(unwelded.warnings.empty());
  CHECK(unwelded.warnings[0].find("not closed") != std::string::npos);
}

TEST_CASE("post-processing reports self-intersections as a warning and in JSON") {
  Mesh mesh = test::template_with_pole_pushed_through();
  const PostprocessOptions options;
  const PostprocessReport report = postprocess::postprocess(mesh, options);
  CHECK(report.output.self_intersecting);
  bool warned = false;
  for (const std::string& w : report.warnings)
    warned |= w.find("intersects itself") != std::string::npos;
  CHECK(warned);

  const nlohmann::json json = nlohmann::json::parse(postprocess_report_json(report, options));
  CHECK(json["output"]["self_intersections"] == report.output.self_intersections);
  CHECK(json["output"]["closed"] == true);
  CHECK(json["output"]["faces"] == 960);
  CHECK(json["options"]["scheme"] == "loop");
  CHECK(json["options"]["subdivision_levels"] == 0);
  CHECK(json["weld"]["merged_vertices"] == 0);
  CHECK(json["warnings"].size() == report.warnings.size());
}

TEST_CASE("post-processing turns an inside-out official random-weights sample outward") {
  // The official code's random-weights generator folds the template: it encloses a negative
  // volume and intersects itself. Welding turns it outward; the self-intersections stay reported.
  const NpyArray<float> official =
      read_npy_float32(test::data_path("oracle/expected_vertices.npy"));
  REQUIRE(official.shape == std::vector<size_t>{3, 482, 3});
  Mesh mesh = make_template_sphere(16);
  set_mesh_vertices(mesh, Eigen::Map<const MatrixX3fR>(official.values.data(), 482, 3));
  const PostprocessReport report = postprocess::postprocess(mesh, PostprocessOptions());
  CHECK(report.input.inward_components == 1);
  CHECK(report.weld.reversed_faces == 960);
  CHECK(report.output.outward_oriented);
  CHECK(report.output.volume == doctest::Approx(-report.input.volume));
  CHECK(report.output.self_intersections == report.input.self_intersections);
  CHECK_FALSE(report.warnings.empty());
}

TEST_CASE("post-processing refuses bad options and an empty mesh") {
  Mesh sphere = make_template_sphere(16);
  PostprocessOptions options;
  options.weld_tolerance = -1;
  CHECK_THROWS_AS(postprocess::postprocess(sphere, options), Error);
  options = PostprocessOptions();
  options.subdivision_levels = kMaxSubdivisionLevels + 1;
  CHECK_THROWS_AS(postprocess::postprocess(sphere, options), Error);
  Mesh empty;
  CHECK_THROWS_WITH_AS(postprocess::postprocess(empty, PostprocessOptions()),
                       "post-processing: the mesh has no faces", Error);
  CHECK(sphere.n_faces() == 960);  // refused options leave the mesh alone

  Mesh collapsing = make_template_sphere(16);
  options = PostprocessOptions();
  options.weld_tolerance = 2.0;  // twice the bounding-box diagonal: every vertex merges
  CHECK_THROWS_WITH_AS(postprocess::postprocess(collapsing, options),
                       doctest::Contains("every face collapsed"), Error);
}
