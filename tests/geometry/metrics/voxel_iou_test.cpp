#include "geometry/metrics/voxel_iou.h"

#include <doctest/doctest.h>

#include <limits>

#include "geometry/error.h"
#include "geometry/mesh_io.h"
#include "geometry/metrics/parity_occupancy.h"
#include "geometry/template_sphere.h"
#include "tests/geometry/metrics/metric_meshes.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::metrics;

TEST_CASE("voxel IoU of two unit cubes overlapping by 3/4 is 0.6 on a grid aligned with them") {
  const MeshArrays cube = test::unit_cube();
  MatrixX3fR shifted = cube.vertices;
  shifted.col(2).array() += 0.25f;
  // Union box [0, 1]² × [0, 1.25]: with N = 40 the faces fall on cell boundaries.
  const VoxelIou r = voxel_iou(cube.vertices, cube.faces, "a", shifted, cube.faces, "b", 40);
  REQUIRE(r.computed);
  CHECK(r.iou == doctest::Approx(0.6));
  CHECK(r.inside_a == 40 * 40 * 32);
  CHECK(r.intersection == 40 * 40 * 24);
  CHECK(voxel_iou(cube.vertices, cube.faces, "a", cube.vertices, cube.faces, "b", 8).iou == 1.0);
}

TEST_CASE("voxel IoU of the real template sphere with a half-size copy is about 1/8") {
  const MeshArrays sphere = extract_mesh_arrays(make_template_sphere(16));
  CHECK(closed_surface_problem(sphere.vertices, sphere.faces).empty());
  const MatrixX3fR half = 0.5f * sphere.vertices;
  const VoxelIou r = voxel_iou(sphere.vertices, sphere.faces, "a", half, sphere.faces, "b", 48);
  REQUIRE(r.computed);
  CHECK(r.iou == doctest::Approx(0.125).epsilon(0.08));
}

TEST_CASE("voxel IoU of open surfaces: a parity vote, marked approximate, with the reason") {
  const MeshArrays cube = test::unit_cube();
  const MatrixX3iR open = cube.faces.topRows(10);  // the x = 1 side removed
  CHECK(closed_surface_problem(cube.vertices, open) == "not closed: 4 boundary edges");
  MatrixX3fR shifted = cube.vertices;
  shifted.col(0).array() += 0.25f;
  // Along x the lines cross only the x = 0 side and call x > 1 inside; the y and z lines
  // outvote them, so the vote still finds the cube exactly.
  const VoxelIou r =
      voxel_iou(shifted, cube.faces, "reconstruction", cube.vertices, open, "asset", 40);
  REQUIRE(r.computed);
  CHECK(r.approximate);
  CHECK(r.a_method == kExactInside);
  CHECK(r.b_method == kParityVoteInside);
  CHECK(r.note == "asset not closed: 4 boundary edges");
  CHECK(r.iou == doctest::Approx(0.6));
  // On a closed surface the vote agrees with Side_of_triangle_mesh.
  const MeshArrays sphere = extract_mesh_arrays(make_template_sphere(16));
  // voxel_iou's grid: the bounding box in 24 steps.
  const Eigen::Vector3d low = sphere.vertices.colwise().minCoeff().cast<double>().transpose();
  const Eigen::Vector3d step =
      (sphere.vertices.colwise().maxCoeff() - sphere.vertices.colwise().minCoeff())
          .cast<double>()
          .transpose() /
      24.0;
  const std::vector<std::uint8_t> vote =
      parity_vote_occupancy(sphere.vertices, sphere.faces, low, step, 24);
  const VoxelIou exact =
      voxel_iou(sphere.vertices, sphere.faces, "a", sphere.vertices, sphere.faces, "b", 24);
  long inside = 0;
  for (const std::uint8_t v : vote) inside += v;
  CHECK(std::abs(inside - exact.inside_a) <= exact.inside_a / 50);
  // A real mesh file: the chicken OBJ is an open surface; its vote gives a sensible solid.
  const MeshArrays chicken =
      extract_mesh_arrays(read_mesh(test::data_path("real/chicken/chicken.obj")).mesh);
  CHECK_FALSE(closed_surface_problem(chicken.vertices, chicken.faces).empty());
  const VoxelIou self =
      voxel_iou(chicken.vertices, chicken.faces, "a", chicken.vertices, chicken.faces, "b", 16);
  CHECK(self.iou == 1.0);
  CHECK(self.inside_a > 16 * 16 * 16 / 20);
  MatrixX3iR twice(24, 3);
  twice << cube.faces, cube.faces;
  CHECK(closed_surface_problem(cube.vertices, twice).rfind("not a manifold surface", 0) == 0);
  CHECK_FALSE(
      voxel_iou(cube.vertices, cube.faces, "a", cube.vertices, MatrixX3iR(0, 3), "b", 8).computed);
  CHECK_THROWS_AS(voxel_iou(cube.vertices, cube.faces, "a", cube.vertices, cube.faces, "b", 1),
                  Error);
}

TEST_CASE("voxel IoU refuses non-finite vertices and overflowing extents before the inside test") {
  // Finding F3/F17: such grids have no meaningful cell centres for CGAL's exact predicates.
  const MeshArrays cube = test::unit_cube();
  MatrixX3fR nan_vertex = cube.vertices;
  nan_vertex(3, 1) = std::numeric_limits<float>::quiet_NaN();
  const VoxelIou with_nan =
      voxel_iou(cube.vertices, cube.faces, "reconstruction", nan_vertex, cube.faces, "asset", 8);
  CHECK_FALSE(with_nan.computed);
  CHECK(with_nan.reason == "asset has a non-finite vertex");
  MatrixX3fR infinite = cube.vertices;
  infinite(0, 0) = std::numeric_limits<float>::infinity();
  CHECK(voxel_iou(infinite, cube.faces, "reconstruction", cube.vertices, cube.faces, "asset", 8)
            .reason == "reconstruction has a non-finite vertex");
  // ±3e38 per axis is finite in float, but the extent 6e38 is not.
  const MatrixX3fR huge = (2.0f * cube.vertices.array() - 1.0f) * 3e38f;
  const VoxelIou overflow =
      voxel_iou(cube.vertices, cube.faces, "reconstruction", huge, cube.faces, "asset", 8);
  CHECK_FALSE(overflow.computed);
  CHECK(overflow.reason == "the surfaces' extent overflows: not voxelised");
  // ±1e38 still voxelises (finite cells), quickly (measured: milliseconds).
  const MatrixX3fR large = (2.0f * cube.vertices.array() - 1.0f) * 1e38f;
  const VoxelIou big =
      voxel_iou(cube.vertices, cube.faces, "reconstruction", large, cube.faces, "asset", 8);
  CHECK(big.computed);
  CHECK(big.inside_b > 0);
}
