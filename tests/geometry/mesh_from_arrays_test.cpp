#include "geometry/mesh_from_arrays.h"

#include <doctest/doctest.h>

#include "geometry/error.h"
#include "geometry/template_sphere.h"

using namespace meshinv;

TEST_CASE("mesh_from_arrays gives back the mesh extract_mesh_arrays took apart") {
  const MeshArrays sphere = extract_mesh_arrays(make_template_sphere(16));
  const Mesh rebuilt = mesh_from_arrays(sphere);
  CHECK(rebuilt.n_vertices() == size_t(sphere.vertices.rows()));
  CHECK(rebuilt.n_faces() == size_t(sphere.faces.rows()));
  const MeshArrays again = extract_mesh_arrays(rebuilt);
  CHECK(again.vertices == sphere.vertices);
  CHECK(again.faces == sphere.faces);
  CHECK(again.uvs == sphere.uvs);
  CHECK(again.face_uvs == sphere.face_uvs);
  // Normals are computed: every vertex normal of the sphere points outwards.
  for (const Mesh::VertexHandle v : rebuilt.vertices()) {
    CHECK((rebuilt.normal(v) | rebuilt.point(v)) > 0);
  }
}

TEST_CASE("mesh_from_arrays refuses bad indices and non-manifold faces, naming the face") {
  const MeshArrays sphere = extract_mesh_arrays(make_template_sphere(16));
  MeshArrays bad = sphere;
  bad.faces(7, 1) = int(sphere.vertices.rows());
  CHECK_THROWS_WITH_AS(mesh_from_arrays(bad), doctest::Contains("face 7 names vertex"), Error);
  bad = sphere;
  bad.face_uvs(3, 2) = -1;
  CHECK_THROWS_WITH_AS(mesh_from_arrays(bad), doctest::Contains("face 3 names UV -1"), Error);
  bad = sphere;
  bad.faces.conservativeResize(sphere.faces.rows() + 1, 3);
  bad.face_uvs.conservativeResize(sphere.faces.rows() + 1, 3);
  bad.faces.bottomRows(1) = sphere.faces.topRows(1);  // the same face twice
  bad.face_uvs.bottomRows(1) = sphere.face_uvs.topRows(1);
  CHECK_THROWS_WITH_AS(mesh_from_arrays(bad), doctest::Contains("non-manifold"), Error);
  bad = sphere;
  bad.face_uvs.conservativeResize(2, 3);
  CHECK_THROWS_WITH_AS(mesh_from_arrays(bad), doctest::Contains("UVs for 2"), Error);
}
