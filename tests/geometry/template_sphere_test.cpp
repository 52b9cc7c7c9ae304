#include "geometry/template_sphere.h"

#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <map>
#include <set>

#include "geometry/error.h"
#include "geometry/mesh_arrays.h"
#include "tests/test_support.h"

using namespace meshinv;

namespace {

// Blender writes 6 decimals.
constexpr float kObjPrecision = 2e-6f;

// Faces keyed by their vertex triple rotated to start at the smallest index (orientation kept),
// each with its corner UVs in that order.
using FaceKey = std::array<int, 3>;
using FaceUvs = std::array<Eigen::Vector2f, 3>;

std::map<FaceKey, FaceUvs> keyed_faces(const MeshArrays& m, const std::vector<int>& vertex_map) {
  std::map<FaceKey, FaceUvs> faces;
  for (int f = 0; f < m.faces.rows(); ++f) {
    int first = 0;
    FaceKey vertices;
    for (int k = 0; k < 3; ++k) {
      const int v = m.faces(f, k);
      vertices[size_t(k)] = vertex_map.empty() ? v : vertex_map[size_t(v)];
      if (vertices[size_t(k)] < vertices[size_t(first)]) first = k;
    }
    FaceKey key;
    FaceUvs uvs;
    for (int k = 0; k < 3; ++k) {
      key[size_t(k)] = vertices[size_t((first + k) % 3)];
      uvs[size_t(k)] = m.uvs.row(m.face_uvs(f, (first + k) % 3)).transpose();
    }
    faces[key] = uvs;
  }
  return faces;
}

void check_matches_official(int rings, int vertices, int faces, int uvs) {
  const MeshArrays ours = extract_mesh_arrays(make_template_sphere(rings));
  const MeshArrays official = extract_mesh_arrays(test::read_official_template(rings));
  CHECK(ours.vertices.rows() == vertices);
  CHECK(ours.faces.rows() == faces);
  CHECK(ours.uvs.rows() == uvs);
  REQUIRE(official.vertices.rows() == vertices);
  REQUIRE(official.faces.rows() == faces);

  // The vertex sets are equal: a bijection within the OBJ's printing precision.
  const std::vector<int> official_to_ours =
      test::match_rows(official.vertices, ours.vertices, kObjPrecision);
  CHECK(std::count(official_to_ours.begin(), official_to_ours.end(), -1) == 0);
  CHECK(std::set<int>(official_to_ours.begin(), official_to_ours.end()).size() == size_t(vertices));

  // The faces are equal as sets (orientation included), and so are their per-corner UVs.
  const auto our_faces = keyed_faces(ours, {});
  const auto official_faces = keyed_faces(official, official_to_ours);
  CHECK(our_faces.size() == size_t(faces));
  float max_uv_error = 0;
  for (const auto& [key, official_uvs] : official_faces) {
    const auto it = our_faces.find(key);
    REQUIRE(it != our_faces.end());
    for (size_t k = 0; k < 3; ++k) {
      max_uv_error =
          std::max(max_uv_error, (it->second[k] - official_uvs[k]).cwiseAbs().maxCoeff());
    }
  }
  CHECK(max_uv_error < kObjPrecision);
}

}  // namespace

TEST_CASE("template sphere with 16 rings equals the official CUB template") {
  check_matches_official(16, 482, 960, 559);
}

TEST_CASE("template sphere with 31 rings equals the official car template") {
  check_matches_official(31, 962, 1920, 1054);
}

TEST_CASE("template sphere UVs follow the reference formula and the seam is at minus x") {
  const double pi = std::acos(-1.0);
  for (const int rings : {5, 16, 31}) {
    const Mesh mesh = make_template_sphere(rings);
    int seam_corners = 0;
    for (const Mesh::HalfedgeHandle h : mesh.halfedges()) {
      if (mesh.is_boundary(h)) continue;
      const Mesh::Point p = mesh.point(mesh.to_vertex_handle(h));
      const Mesh::TexCoord2D t = mesh.texcoord2D(h);
      CHECK(t[1] == doctest::Approx(0.5 + std::asin(double(p[1])) / pi).epsilon(1e-5));
      if (std::abs(p[1]) > 0.9999f) continue;  // poles: u is the segment midpoint
      double u = 0.5 - std::atan2(double(p[2]), double(p[0])) / (2 * pi);
      if (std::abs(p[2]) < 1e-6f && p[0] < 0) {  // the seam: u = 0 on one side, 1 on the other
        ++seam_corners;
        CHECK((std::abs(t[0]) < 1e-6f || std::abs(t[0] - 1) < 1e-6f));
        continue;
      }
      CHECK(t[0] == doctest::Approx(u).epsilon(1e-5));
    }
    CHECK(seam_corners > 0);
  }
}

TEST_CASE("template sphere faces are CCW in UV space and outward in 3D") {
  const MeshArrays m = extract_mesh_arrays(make_template_sphere(16));
  for (int f = 0; f < m.faces.rows(); ++f) {
    const Eigen::Vector2f a = m.uvs.row(m.face_uvs(f, 0)), b = m.uvs.row(m.face_uvs(f, 1)),
                          c = m.uvs.row(m.face_uvs(f, 2));
    const Eigen::Vector2f ab = b - a, ac = c - a;
    CHECK(ab.x() * ac.y() - ab.y() * ac.x() > 0);
    const Eigen::Vector3f p0 = m.vertices.row(m.faces(f, 0)), p1 = m.vertices.row(m.faces(f, 1)),
                          p2 = m.vertices.row(m.faces(f, 2));
    CHECK((p1 - p0).cross(p2 - p0).dot(p0 + p1 + p2) > 0);
  }
}

TEST_CASE("template sphere triangulation is mirror-symmetric about x = 0") {
  for (const int rings : {16, 31}) {
    const MeshArrays m = extract_mesh_arrays(make_template_sphere(rings));
    MatrixX3fR mirrored = m.vertices;
    mirrored.col(0) *= -1.0f;
    const std::vector<int> mirror = test::match_rows(mirrored, m.vertices, 1e-5f);
    std::set<std::array<int, 3>> faces;
    for (int f = 0; f < m.faces.rows(); ++f) {
      std::array<int, 3> key = {m.faces(f, 0), m.faces(f, 1), m.faces(f, 2)};
      std::sort(key.begin(), key.end());
      faces.insert(key);
    }
    for (int f = 0; f < m.faces.rows(); ++f) {
      std::array<int, 3> key;
      for (int k = 0; k < 3; ++k) key[size_t(k)] = mirror[size_t(m.faces(f, k))];
      std::sort(key.begin(), key.end());
      CHECK(faces.count(key) == 1);
    }
  }
}

TEST_CASE("template sphere rejects degenerate ring counts") {
  CHECK_THROWS_AS(make_template_sphere(1), Error);
  CHECK_THROWS_AS(make_template_sphere(16, 2), Error);
}
