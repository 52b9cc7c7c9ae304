#include "geometry/assets/canonical_frame.h"

#include <doctest/doctest.h>

#include <Eigen/LU>
#include <fstream>

#include "geometry/assets/asset_table.h"
#include "geometry/error.h"
#include "tests/test_support.h"

using namespace meshinv;

namespace {

// A closed box [lo, hi] of 12 triangles.
Mesh box(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  Mesh mesh;
  Mesh::VertexHandle v[8];
  for (int i = 0; i < 8; ++i) {
    v[i] = mesh.add_vertex(
        Mesh::Point(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z()));
  }
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    mesh.add_face(v[q[0]], v[q[1]], v[q[2]]);
    mesh.add_face(v[q[0]], v[q[2]], v[q[3]]);
  }
  return mesh;
}

Eigen::Vector3f low_corner(const Mesh& mesh) {
  Eigen::Vector3f low = Eigen::Vector3f::Constant(1e9f);
  for (const auto v : mesh.vertices()) {
    const auto p = mesh.point(v);
    low = low.cwiseMin(Eigen::Vector3f(p[0], p[1], p[2]));
  }
  return low;
}

}  // namespace

TEST_CASE("axis mappings are signed permutations with determinant +1") {
  Eigen::Matrix3f expected;
  expected << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  CHECK(parse_axis_mapping("z,x,y") == expected);
  CHECK(parse_axis_mapping(" x , y , z ") == Eigen::Matrix3f::Identity());
  CHECK(parse_axis_mapping("-x,z,y").determinant() == doctest::Approx(1));
  CHECK_THROWS_WITH_AS(parse_axis_mapping("x,z,y"), doctest::Contains("determinant"), Error);
  CHECK_THROWS_WITH_AS(parse_axis_mapping("x,x,y"), doctest::Contains("repeats"), Error);
  CHECK_THROWS_AS(parse_axis_mapping("x,y"), Error);
  CHECK_THROWS_AS(parse_axis_mapping("x,y,w"), Error);
}

TEST_CASE("canonicalise centres the bounding box and scales the largest half-extent to 1") {
  // A 'car' 4 long (file x), 1.2 high (file y), 2 wide (file z), off-centre.
  Mesh mesh = box({1, 5, -2}, {5, 6.2f, 0});
  const CanonicalPlacement placement = canonicalise(mesh, parse_axis_mapping("z,x,y"));
  CHECK(placement.scale == doctest::Approx(0.5f));
  const Eigen::Vector3f low = low_corner(mesh);
  CHECK(low.x() == doctest::Approx(-0.5f));  // width 2 → [−0.5, 0.5]
  CHECK(low.y() == doctest::Approx(-1.0f));  // length 4 → [−1, 1]
  CHECK(low.z() == doctest::Approx(-0.3f));  // height 1.2 → [−0.3, 0.3]
  CHECK(mirror_symmetry_error(mesh).max < 1e-6f);
}

TEST_CASE("the mirror symmetry error sees an asymmetric shape") {
  Mesh mesh = box({0, 0, 0}, {1, 1, 1});
  // One corner pulled out to +x: its mirror image lies outside the surface.
  mesh.set_point(Mesh::VertexHandle(7), Mesh::Point(1.5f, 1, 1));
  canonicalise(mesh, Eigen::Matrix3f::Identity());
  const SymmetryError error = mirror_symmetry_error(mesh);
  CHECK(error.max > 0.1f);
  CHECK(error.mean > 0.01f);
}

TEST_CASE("canonicalise rejects a mesh without extent") {
  Mesh mesh;
  const auto a = mesh.add_vertex(Mesh::Point(1, 1, 1));
  const auto b = mesh.add_vertex(Mesh::Point(1, 1, 1));
  const auto c = mesh.add_vertex(Mesh::Point(1, 1, 1));
  mesh.add_face(a, b, c);
  CHECK_THROWS_WITH_AS(canonicalise(mesh, Eigen::Matrix3f::Identity()),
                       doctest::Contains("no extent"), Error);
}

TEST_CASE("asset tables name the file and row of a bad entry") {
  test::ScratchFolder scratch;
  const std::string path = scratch.file("table.csv");
  auto write = [&](const std::string& text) { std::ofstream(path) << text; };
  write(
      "id,source,axes,texture,split,note\na,a.obj,\"x,y,z\",,train,\"one, two\"\n"
      "b,b.obj,\"z,x,y\",b.png,val,\n");
  const std::vector<AssetEntry> entries = read_asset_table(path);
  REQUIRE(entries.size() == 2);
  CHECK(entries[0].note == "one, two");
  CHECK(entries[1].texture == "b.png");
  CHECK(entries[1].rotation == parse_axis_mapping("z,x,y"));
  write("id,source,axes,texture,split,note\na,a.obj,\"x,y,z\",,test,\n");
  CHECK_THROWS_WITH_AS(read_asset_table(path), doctest::Contains("split must be train or val"),
                       Error);
  write("id,source,axes,texture,split,note\na,a.obj,\"x,y,z\",,train,\na,b.obj,\"x,y,z\",,val,\n");
  CHECK_THROWS_WITH_AS(read_asset_table(path), doctest::Contains("id repeats"), Error);
  write("id,source,axes,texture,split,note\na,a.obj,\"x,z,y\",,train,\n");
  CHECK_THROWS_WITH_AS(read_asset_table(path), doctest::Contains("row 1"), Error);
  write("id,source,texture,split,note\n");
  CHECK_THROWS_WITH_AS(read_asset_table(path), doctest::Contains("no column 'axes'"), Error);
}
