#include "geometry/postprocess/subdivide.h"

#include <doctest/doctest.h>

#include <OpenMesh/Tools/Subdivider/Uniform/LoopT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/Sqrt3T.hh>
#include <algorithm>
#include <set>
#include <utility>

#include "geometry/error.h"
#include "geometry/mesh_arrays.h"
#include "geometry/postprocess/mesh_checks.h"
#include "geometry/template_sphere.h"
#include "tests/geometry/postprocess/test_meshes.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::postprocess;

namespace {

using UvSet = std::set<std::pair<float, float>>;

// The corner UVs of every vertex (its wedges).
std::vector<UvSet> wedges(const Mesh& mesh) {
  std::vector<UvSet> uvs(mesh.n_vertices());
  for (const Mesh::FaceHandle f : mesh.faces()) {
    for (const Mesh::HalfedgeHandle h : mesh.fh_range(f)) {
      const Mesh::TexCoord2D& t = mesh.texcoord2D(h);
      uvs[size_t(mesh.to_vertex_handle(h).idx())].insert({t[0], t[1]});
    }
  }
  return uvs;
}

// Signed area of each face in UV space and the longest UV edge.
std::pair<float, float> uv_area_range_and_longest_edge(const Mesh& mesh, float& min_area) {
  min_area = 1e30f;
  float longest = 0, total = 0;
  for (const Mesh::FaceHandle f : mesh.faces()) {
    std::vector<Mesh::TexCoord2D> t;
    for (const Mesh::HalfedgeHandle h : mesh.fh_range(f)) t.push_back(mesh.texcoord2D(h));
    const Mesh::TexCoord2D a = t[1] - t[0], b = t[2] - t[0];
    const float area = 0.5f * (a[0] * b[1] - a[1] * b[0]);
    min_area = std::min(min_area, area);
    total += area;
    for (int k = 0; k < 3; ++k)
      longest = std::max(longest, (t[size_t(k)] - t[size_t((k + 1) % 3)]).norm());
  }
  return {total, longest};
}

// Old vertices keep their wedges: a texture lookup at them is unchanged.
void check_old_wedges_kept(const Mesh& before, const Mesh& after) {
  const std::vector<UvSet> old_uvs = wedges(before), new_uvs = wedges(after);
  int changed = 0;
  for (size_t v = 0; v < old_uvs.size(); ++v) changed += old_uvs[v] != new_uvs[v];
  CHECK(changed == 0);
}

void check_counts(const Mesh& before, const Mesh& after, SubdivisionScheme scheme, int levels) {
  const MeshChecks a = check_mesh(before), b = check_mesh(after);
  int faces = a.faces, vertices = a.vertices, edges = a.vertices + a.faces - a.euler_characteristic;
  for (int level = 0; level < levels; ++level) {
    if (scheme == SubdivisionScheme::loop) {
      vertices += edges;
      edges = 2 * edges + 3 * faces;
      faces *= 4;
    } else {
      vertices += faces;
      edges += 3 * faces;
      faces *= 3;
    }
  }
  CHECK(b.faces == faces);
  CHECK(b.vertices == vertices);
  CHECK(b.euler_characteristic == a.euler_characteristic);
  CHECK(b.closed == a.closed);
  CHECK(b.components == a.components);
  CHECK(b.two_manifold == a.two_manifold);
}

MatrixX3fR positions(const Mesh& mesh) { return extract_mesh_arrays(mesh).vertices; }

}  // namespace

TEST_CASE("Loop and sqrt3 subdivision of the templates keep topology and wedges and UV charts") {
  for (const int rings : {16, 31}) {
    const Mesh sphere = make_template_sphere(rings);
    float old_min_area = 0;
    const auto [old_total, old_longest] = uv_area_range_and_longest_edge(sphere, old_min_area);
    for (const SubdivisionScheme scheme : {SubdivisionScheme::loop, SubdivisionScheme::sqrt3}) {
      const int levels = rings == 16 ? 2 : 1;
      Mesh refined = sphere;
      subdivide(refined, scheme, levels);
      CAPTURE(to_string(scheme));
      check_counts(sphere, refined, scheme, levels);
      check_old_wedges_kept(sphere, refined);
      const MeshChecks c = check_mesh(refined);
      CHECK(c.outward_oriented);
      CHECK_FALSE(c.self_intersecting);
      CHECK(c.degenerate_faces == 0);
      // Every new UV triangle lies inside one chart: CCW like the template's, the same total
      // area (the charts are tiled, not folded), and no edge jumping across the u = 0 | 1 seam.
      float min_area = 0;
      const auto [total, longest] = uv_area_range_and_longest_edge(refined, min_area);
      CHECK(min_area > 0);
      CHECK(total == doctest::Approx(old_total).epsilon(1e-4));
      CHECK(longest <= old_longest + 1e-6f);
      // Smoothing pulls vertices inside the unit sphere, never far.
      const Eigen::VectorXf radius = positions(refined).rowwise().norm();
      CHECK(radius.maxCoeff() <= 1.0f + 1e-6f);
      CHECK(radius.minCoeff() > 0.97f);
    }
  }
}

TEST_CASE("new vertices on an edge get one UV per side of a UV seam") {
  const Mesh sphere = make_template_sphere(16);
  Mesh refined = sphere;
  subdivide(refined, SubdivisionScheme::loop, 1);
  // The seam (u = 0 ≡ 1) has 16 edges between its 17 vertices (poles included); each new edge
  // vertex on it has the wedges u = 0 and u = 1.
  const std::vector<UvSet> uvs = wedges(refined);
  int seam_edge_points = 0;
  for (size_t v = sphere.n_vertices(); v < uvs.size(); ++v) {
    bool zero = false, one = false;
    for (const auto& [u, w] : uvs[v]) {
      zero |= u == 0.0f;
      one |= u == 1.0f;
    }
    if (zero && one) {
      ++seam_edge_points;
      CHECK(uvs[v].size() == 2);
    }
  }
  CHECK(seam_edge_points == 14);  // 16 seam edges less the two pole edges (poles' own u)
}

TEST_CASE("Loop and sqrt3 positions match OpenMesh's own subdividers") {
  for (const Mesh& mesh : {make_template_sphere(16), test::deformed_template(16, 11, 0.2f)}) {
    Mesh ours_loop = mesh, theirs_loop = mesh;
    subdivide(ours_loop, SubdivisionScheme::loop, 2);
    OpenMesh::Subdivider::Uniform::LoopT<Mesh> loop;
    REQUIRE(loop(theirs_loop, 2));
    REQUIRE(theirs_loop.n_vertices() == ours_loop.n_vertices());
    const std::vector<int> loop_match =
        test::match_rows(positions(ours_loop), positions(theirs_loop), 1e-5f);
    CHECK(std::count(loop_match.begin(), loop_match.end(), -1) == 0);

    // One √3 step: the same positions (old vertices smoothed, centroids), though our seam edges
    // stay unflipped.
    Mesh ours_sqrt3 = mesh, theirs_sqrt3 = mesh;
    subdivide(ours_sqrt3, SubdivisionScheme::sqrt3, 1);
    OpenMesh::Subdivider::Uniform::Sqrt3T<Mesh> sqrt3;
    REQUIRE(sqrt3(theirs_sqrt3, 1));
    REQUIRE(theirs_sqrt3.n_vertices() == ours_sqrt3.n_vertices());
    const std::vector<int> sqrt3_match =
        test::match_rows(positions(ours_sqrt3), positions(theirs_sqrt3), 1e-5f);
    CHECK(std::count(sqrt3_match.begin(), sqrt3_match.end(), -1) == 0);
  }
}

TEST_CASE("subdivision of a deformed template and the open chicken") {
  const Mesh deformed = test::deformed_template(16, 9, 0.1f);
  for (const SubdivisionScheme scheme : {SubdivisionScheme::loop, SubdivisionScheme::sqrt3}) {
    Mesh refined = deformed;
    subdivide(refined, scheme, 1);
    check_counts(deformed, refined, scheme, 1);
    check_old_wedges_kept(deformed, refined);
  }
  const Mesh chicken = test::chicken();
  const MeshChecks before = check_mesh(chicken);
  Mesh loop = chicken, sqrt3 = chicken;
  subdivide(loop, SubdivisionScheme::loop, 1);
  subdivide(sqrt3, SubdivisionScheme::sqrt3, 1);
  check_counts(chicken, loop, SubdivisionScheme::loop, 1);
  check_counts(chicken, sqrt3, SubdivisionScheme::sqrt3, 1);
  check_old_wedges_kept(chicken, loop);
  check_old_wedges_kept(chicken, sqrt3);
  // Loop splits every boundary edge; √3 keeps boundary edges unflipped and unsplit.
  CHECK(check_mesh(loop).boundary_edges == 2 * before.boundary_edges);
  CHECK(check_mesh(sqrt3).boundary_edges == before.boundary_edges);
}

TEST_CASE("Loop keeps a flat open grid flat and splits its boundary") {
  // A 4×4-quad grid in z = 0, split into triangles, with planar UVs = positions.
  Mesh grid;
  for (int y = 0; y <= 4; ++y) {
    for (int x = 0; x <= 4; ++x) grid.add_vertex(Mesh::Point(float(x), float(y), 0));
  }
  const auto add = [&](int a, int b, int c) {
    const Mesh::FaceHandle f =
        grid.add_face(Mesh::VertexHandle(a), Mesh::VertexHandle(b), Mesh::VertexHandle(c));
    for (const Mesh::HalfedgeHandle h : grid.fh_range(f)) {
      const Mesh::Point& p = grid.point(grid.to_vertex_handle(h));
      grid.set_texcoord2D(h, Mesh::TexCoord2D(p[0] / 4, p[1] / 4));
    }
  };
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 4; ++x) {
      const int v = y * 5 + x;
      add(v, v + 1, v + 6);
      add(v, v + 6, v + 5);
    }
  }
  const Mesh grid_before = grid;
  subdivide(grid, SubdivisionScheme::loop, 2);
  float z = 0;
  for (const Mesh::VertexHandle v : grid.vertices()) z = std::max(z, std::abs(grid.point(v)[2]));
  CHECK(z == 0);
  CHECK(check_mesh(grid).boundary_edges == 16 * 4);
  CHECK(check_mesh(grid).euler_characteristic == 1);
  check_old_wedges_kept(grid_before, grid);
}

TEST_CASE("bad subdivision levels and scheme names are refused") {
  Mesh sphere = make_template_sphere(16);
  CHECK_THROWS_AS(subdivide(sphere, SubdivisionScheme::loop, -1), Error);
  CHECK_THROWS_AS(subdivide(sphere, SubdivisionScheme::loop, kMaxSubdivisionLevels + 1), Error);
  CHECK(parse_subdivision_scheme("loop") == SubdivisionScheme::loop);
  CHECK(parse_subdivision_scheme("sqrt3") == SubdivisionScheme::sqrt3);
  CHECK_THROWS_WITH_AS(parse_subdivision_scheme("butterfly"),
                       "unknown subdivision scheme 'butterfly' (valid: loop, sqrt3)", Error);
  Mesh unchanged = sphere;
  subdivide(unchanged, SubdivisionScheme::sqrt3, 0);
  CHECK(unchanged.n_faces() == sphere.n_faces());
}
