#include "geometry/postprocess/weld_seams.h"

#include <doctest/doctest.h>

#include <map>
#include <set>
#include <tuple>

#include "geometry/error.h"
#include "geometry/mesh_arrays.h"
#include "geometry/mesh_io.h"
#include "geometry/postprocess/mesh_checks.h"
#include "geometry/template_sphere.h"
#include "tests/geometry/postprocess/test_meshes.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::postprocess;

namespace {

// Each face as (corner positions, corner UVs), starting at its smallest position so that the same
// oriented triangle compares equal whatever corner it starts at.
using Corner = std::tuple<float, float, float, float, float>;
std::multiset<std::vector<Corner>> oriented_corners(const Mesh& mesh) {
  std::multiset<std::vector<Corner>> faces;
  for (const Mesh::FaceHandle f : mesh.faces()) {
    std::vector<Corner> corners;
    for (const Mesh::HalfedgeHandle h : mesh.fh_range(f)) {
      const Mesh::Point& p = mesh.point(mesh.to_vertex_handle(h));
      const Mesh::TexCoord2D& t = mesh.texcoord2D(h);
      corners.emplace_back(p[0], p[1], p[2], t[0], t[1]);
    }
    std::rotate(corners.begin(), std::min_element(corners.begin(), corners.end()), corners.end());
    faces.insert(corners);
  }
  return faces;
}

void check_closed_outward(const Mesh& mesh) {
  const MeshChecks c = check_mesh(mesh);
  CHECK(c.closed);
  CHECK(c.two_manifold);
  CHECK(c.outward_oriented);
  CHECK(c.components == 1);
  CHECK(c.euler_characteristic == 2);
}

}  // namespace

TEST_CASE("welding the templates finds nothing to do: their seam vertices are shared") {
  for (const int rings : {16, 31}) {
    const Mesh sphere = make_template_sphere(rings);
    Mesh welded = sphere;
    const WeldReport report = weld_seams(welded, 1e-6);
    CHECK(report.merged_vertices == 0);
    CHECK(report.collapsed_faces == 0);
    CHECK(report.reversed_faces == 0);
    CHECK(report.split_vertices == 0);
    const MeshArrays a = extract_mesh_arrays(sphere), b = extract_mesh_arrays(welded);
    CHECK(a.vertices == b.vertices);
    CHECK(a.faces == b.faces);
    CHECK(a.uvs == b.uvs);
    CHECK(a.face_uvs == b.face_uvs);
  }
}

TEST_CASE("welding a fully split template gives back the closed template with its wedge UVs") {
  for (const int rings : {16, 31}) {
    const Mesh sphere = make_template_sphere(rings);
    Mesh soup = test::split_every_vertex(sphere);
    REQUIRE(soup.n_vertices() == 3 * sphere.n_faces());
    CHECK_FALSE(check_mesh(soup).closed);
    const WeldReport report = weld_seams(soup, 0.0);
    CHECK(report.merged_vertices == int(3 * sphere.n_faces() - sphere.n_vertices()));
    CHECK(report.split_vertices == 0);
    CHECK(report.reversed_faces == 0);
    CHECK(soup.n_vertices() == sphere.n_vertices());
    CHECK(soup.n_faces() == sphere.n_faces());
    CHECK(oriented_corners(soup) == oriented_corners(sphere));
    check_closed_outward(soup);
  }
}

TEST_CASE("welding within a tolerance merges positions perturbed by float noise") {
  const Mesh deformed = test::deformed_template(16, 5, 0.1f);
  Mesh soup = test::split_every_vertex(deformed);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> noise(-1e-6f, 1e-6f);
  for (const Mesh::VertexHandle v : soup.vertices()) {
    soup.set_point(v, soup.point(v) + Mesh::Point(noise(rng), noise(rng), noise(rng)));
  }
  Mesh exact = soup;
  CHECK(weld_seams(exact, 0.0).merged_vertices == 0);  // nothing bit-identical left
  const WeldReport report = weld_seams(soup, 1e-5);
  CHECK(soup.n_vertices() == deformed.n_vertices());
  CHECK(report.merged_vertices == int(3 * deformed.n_faces() - deformed.n_vertices()));
  check_closed_outward(soup);
}

TEST_CASE("welding orients reversed faces consistently and outward") {
  const Mesh sphere = make_template_sphere(16);
  // Every third face reversed in the soup (its corner UVs with it).
  Mesh soup = test::split_every_vertex(sphere);
  Mesh mixed;
  for (const Mesh::VertexHandle v : soup.vertices()) mixed.add_vertex(soup.point(v));
  for (const Mesh::FaceHandle f : soup.faces()) {
    std::vector<Mesh::VertexHandle> corners;
    std::vector<Mesh::TexCoord2D> uvs;
    for (const Mesh::HalfedgeHandle h : soup.fh_range(f)) {
      corners.push_back(soup.to_vertex_handle(h));
      uvs.push_back(soup.texcoord2D(h));
    }
    if (f.idx() % 3 == 0) {
      std::reverse(corners.begin(), corners.end());
      std::reverse(uvs.begin(), uvs.end());
    }
    const Mesh::FaceHandle g = mixed.add_face(corners);
    for (const Mesh::HalfedgeHandle h : mixed.fh_range(g)) {
      for (size_t k = 0; k < 3; ++k) {
        if (mixed.to_vertex_handle(h) == corners[k]) mixed.set_texcoord2D(h, uvs[k]);
      }
    }
  }
  CHECK(oriented_corners(mixed) != oriented_corners(sphere));
  const WeldReport report = weld_seams(mixed, 0.0);
  CHECK(report.reversed_faces > 0);
  CHECK(oriented_corners(mixed) == oriented_corners(sphere));
  check_closed_outward(mixed);

  // A whole inward sphere is turned outward.
  Mesh inward = test::reversed(sphere);
  CHECK(weld_seams(inward, 0.0).reversed_faces == int(sphere.n_faces()));
  CHECK(oriented_corners(inward) == oriented_corners(sphere));
}

TEST_CASE("welding an OBJ written and read back is a no-op on the template") {
  const test::ScratchFolder folder;
  write_textured_mesh(folder.file("sphere.obj"), make_template_sphere(16), Image(4, 4, 3));
  Mesh mesh = read_mesh(folder.file("sphere.obj")).mesh;
  const WeldReport report = weld_seams(mesh, 1e-6);
  CHECK(report.merged_vertices == 0);
  CHECK(report.reversed_faces == 0);
  check_closed_outward(mesh);
}

TEST_CASE("welding the chicken") {
  Mesh chicken = test::chicken();
  const MeshChecks before = check_mesh(chicken);
  const WeldReport report = weld_seams(chicken, 1e-6 * 40);
  const MeshChecks after = check_mesh(chicken);
  MESSAGE("chicken weld: merged " << report.merged_vertices << ", collapsed "
                                  << report.collapsed_faces << ", reversed "
                                  << report.reversed_faces << ", split " << report.split_vertices
                                  << "; boundary edges " << before.boundary_edges << " -> "
                                  << after.boundary_edges << ", components " << before.components
                                  << " -> " << after.components);
  CHECK(after.two_manifold);
  CHECK(after.boundary_edges <= before.boundary_edges);
  CHECK(after.faces == before.faces - report.collapsed_faces);
}

TEST_CASE("a negative or NaN weld tolerance is refused") {
  Mesh sphere = make_template_sphere(16);
  CHECK_THROWS_AS(weld_seams(sphere, -1.0), Error);
  CHECK_THROWS_AS(weld_seams(sphere, std::nan("")), Error);
}
