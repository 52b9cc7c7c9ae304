#include "geometry/postprocess/surface_mesh_conversion.h"

#include <doctest/doctest.h>

#include "geometry/mesh_arrays.h"
#include "geometry/template_sphere.h"
#include "tests/geometry/postprocess/test_meshes.h"

using namespace meshinv;
using namespace meshinv::postprocess;

namespace {

// Same positions, faces (corner order included) and corner UVs, bit for bit.
void check_same_mesh(const Mesh& a, const Mesh& b) {
  const MeshArrays x = extract_mesh_arrays(a), y = extract_mesh_arrays(b);
  REQUIRE(x.vertices.rows() == y.vertices.rows());
  REQUIRE(x.faces.rows() == y.faces.rows());
  CHECK(x.vertices == y.vertices);
  CHECK(x.faces == y.faces);
  int uv_mismatches = 0;
  for (int f = 0; f < x.faces.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      if (x.uvs.row(x.face_uvs(f, k)) != y.uvs.row(y.face_uvs(f, k))) ++uv_mismatches;
    }
  }
  CHECK(uv_mismatches == 0);
}

}  // namespace

TEST_CASE("Surface_mesh conversion keeps vertices and faces and wedge UVs of the templates") {
  for (const int rings : {16, 31}) {
    const Mesh sphere = make_template_sphere(rings);
    const SurfaceMesh surface = to_surface_mesh(sphere);
    CHECK(surface.number_of_vertices() == sphere.n_vertices());
    CHECK(surface.number_of_faces() == sphere.n_faces());
    CHECK(surface.number_of_edges() == sphere.n_edges());
    // Corner UV of the halfedge into vertex v of face f: compare one face by hand.
    const auto uv = surface.property_map<SurfaceMesh::Halfedge_index, SurfaceUv>(kUvProperty);
    REQUIRE(uv.second);
    const Mesh::FaceHandle f0(0);
    for (const Mesh::HalfedgeHandle h : sphere.fh_range(f0)) {
      bool found = false;
      for (const auto g :
           surface.halfedges_around_face(surface.halfedge(SurfaceMesh::Face_index(0)))) {
        if (int(surface.target(g)) != sphere.to_vertex_handle(h).idx()) continue;
        found = true;
        CHECK(get(uv.first, g).x() == double(sphere.texcoord2D(h)[0]));
        CHECK(get(uv.first, g).y() == double(sphere.texcoord2D(h)[1]));
      }
      CHECK(found);
    }
    check_same_mesh(sphere, from_surface_mesh(surface));
  }
}

TEST_CASE("Surface_mesh conversion round trip of a deformed template and the chicken") {
  const Mesh deformed = test::deformed_template(16, 7, 0.2f);
  check_same_mesh(deformed, from_surface_mesh(to_surface_mesh(deformed)));
  const Mesh chicken = test::chicken();
  check_same_mesh(chicken, from_surface_mesh(to_surface_mesh(chicken)));
}

TEST_CASE("a Surface_mesh without UVs converts with zero UVs") {
  SurfaceMesh surface;
  const auto a = surface.add_vertex({0, 0, 0}), b = surface.add_vertex({1, 0, 0}),
             c = surface.add_vertex({0, 1, 0});
  surface.add_face(a, b, c);
  const Mesh mesh = from_surface_mesh(surface);
  CHECK(mesh.n_faces() == 1);
  for (const Mesh::HalfedgeHandle h : mesh.fh_range(Mesh::FaceHandle(0))) {
    CHECK(mesh.texcoord2D(h) == Mesh::TexCoord2D(0, 0));
  }
}
