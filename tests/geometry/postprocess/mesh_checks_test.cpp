#include "geometry/postprocess/mesh_checks.h"

#include <doctest/doctest.h>

#include <cmath>

#include "geometry/mesh_arrays.h"
#include "geometry/npy.h"
#include "geometry/template_sphere.h"
#include "tests/geometry/postprocess/test_meshes.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::postprocess;

namespace {

constexpr double kPi = 3.14159265358979323846;

void check_clean_sphere(const MeshChecks& c) {
  CHECK(c.closed);
  CHECK(c.boundary_edges == 0);
  CHECK(c.two_manifold);
  CHECK(c.outward_oriented);
  CHECK(c.inward_components == 0);
  CHECK(c.components == 1);
  CHECK(c.euler_characteristic == 2);
  CHECK(c.degenerate_faces == 0);
  CHECK(c.isolated_vertices == 0);
  CHECK_FALSE(c.self_intersecting);
  CHECK(c.self_intersections == 0);
  CHECK(c.volume > 0);
}

}  // namespace

TEST_CASE("the 16- and 31-ring templates pass every check") {
  for (const int rings : {16, 31}) {
    const Mesh sphere = make_template_sphere(rings);
    const MeshChecks c = check_mesh(sphere);
    CHECK(c.vertices == 2 + (rings - 1) * kTemplateSegments);
    CHECK(c.faces == 2 * kTemplateSegments * (rings - 1));
    check_clean_sphere(c);
    // An inscribed polyhedron: a little less than the unit ball's 4π/3.
    CHECK(c.volume < 4 * kPi / 3);
    CHECK(c.volume > 0.95 * 4 * kPi / 3);
  }
}

TEST_CASE("deformed templates from random mesh maps and the official generator pass every check") {
  for (const unsigned seed : {1u, 2u, 3u})
    check_clean_sphere(check_mesh(test::deformed_template(16, seed, test::kUnfoldedAmplitude)));
  check_clean_sphere(check_mesh(test::deformed_template(31, 4, test::kUnfoldedAmplitude)));
  // The official code's vertices for three samples of its random-weights checkpoint.
  const NpyArray<float> official =
      read_npy_float32(test::data_path("oracle/expected_vertices.npy"));
  REQUIRE(official.shape == std::vector<size_t>{3, 482, 3});
  for (int sample = 0; sample < 3; ++sample) {
    Mesh mesh = make_template_sphere(16);
    set_mesh_vertices(
        mesh, Eigen::Map<const MatrixX3fR>(official.values.data() + sample * 482 * 3, 482, 3));
    const MeshChecks c = check_mesh(mesh);
    CHECK(c.closed);
    CHECK(c.two_manifold);
    CHECK(c.euler_characteristic == 2);
    MESSAGE("official sample " << sample << ": volume " << c.volume << ", self-intersections "
                               << c.self_intersections);
  }
}

TEST_CASE("a pole pushed through the sphere is reported as self-intersecting") {
  const MeshChecks c = check_mesh(test::template_with_pole_pushed_through());
  CHECK(c.self_intersecting);
  // The 32 pole-fan faces cross the southern cap: many pairs, each counted once.
  CHECK(c.self_intersections >= 32);
  CHECK(c.closed);
  CHECK(c.two_manifold);
  CHECK(c.components == 1);
}

TEST_CASE("two overlapping spheres are two components that intersect each other") {
  Mesh a = make_template_sphere(16);
  const Mesh b = make_template_sphere(16);
  std::vector<Mesh::VertexHandle> moved;
  for (const Mesh::VertexHandle v : b.vertices()) {
    moved.push_back(a.add_vertex(b.point(v) + Mesh::Point(0.5f, 0, 0)));
  }
  for (const Mesh::FaceHandle f : b.faces()) {
    std::vector<Mesh::VertexHandle> corners;
    for (const Mesh::VertexHandle v : b.fv_range(f)) corners.push_back(moved[size_t(v.idx())]);
    a.add_face(corners);
  }
  const MeshChecks c = check_mesh(a);
  CHECK(c.components == 2);
  CHECK(c.euler_characteristic == 4);
  CHECK(c.closed);
  CHECK(c.outward_oriented);
  CHECK(c.self_intersecting);
  CHECK(c.self_intersections > 0);
}

TEST_CASE("a reversed template is inward and a template with a hole is open") {
  const MeshChecks inward = check_mesh(test::reversed(make_template_sphere(16)));
  CHECK(inward.closed);
  CHECK(inward.inward_components == 1);
  CHECK_FALSE(inward.outward_oriented);
  CHECK(inward.volume < 0);

  Mesh holed = make_template_sphere(16);
  holed.request_face_status();
  holed.request_edge_status();
  holed.request_vertex_status();
  holed.delete_face(Mesh::FaceHandle(100), false);
  holed.garbage_collection();
  const MeshChecks open = check_mesh(holed);
  CHECK_FALSE(open.closed);
  CHECK(open.boundary_edges == 3);
  CHECK_FALSE(open.outward_oriented);
  CHECK(open.euler_characteristic == 1);
  CHECK(open.volume == 0);  // open components enclose nothing
}

TEST_CASE("degenerate faces are counted") {
  Mesh mesh = make_template_sphere(16);
  // Two vertices of face 200 on one point: the face and its neighbour across that edge collapse.
  const auto corners = mesh.fv_range(Mesh::FaceHandle(200)).to_vector();
  mesh.set_point(corners[1], mesh.point(corners[0]));
  const MeshChecks c = check_mesh(mesh);
  CHECK(c.degenerate_faces == 2);
}

TEST_CASE("the chicken is checked") {
  const MeshChecks c = check_mesh(test::chicken());
  MESSAGE("chicken: " << c.vertices << " vertices, " << c.faces << " faces, " << c.components
                      << " components, " << c.boundary_edges << " boundary edges, "
                      << c.non_manifold_vertices << " non-manifold vertices, "
                      << c.self_intersections << " self-intersections, " << c.degenerate_faces
                      << " degenerate, volume " << c.volume << ", chi " << c.euler_characteristic);
  CHECK(c.vertices == 1433);
  CHECK(c.faces == 1350 * 2 + 24);
  // A game model: separate open parts (body, eyes, ...) pushed into each other.
  CHECK(c.components > 1);
  CHECK_FALSE(c.closed);
  CHECK(c.two_manifold);
  CHECK(c.self_intersecting);
  CHECK(c.degenerate_faces == 0);
}
