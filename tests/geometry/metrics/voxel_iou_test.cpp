#include "geometry/metrics/voxel_iou.h"

#include <doctest/doctest.h>

#include "geometry/error.h"
#include "geometry/mesh_io.h"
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

TEST_CASE("voxel IoU says why for open and non-manifold surfaces instead of a number") {
  const MeshArrays cube = test::unit_cube();
  const MatrixX3iR open = cube.faces.topRows(10);  // the x = 1 side removed
  CHECK(closed_surface_problem(cube.vertices, open) == "not closed: 4 boundary edges");
  const VoxelIou r =
      voxel_iou(cube.vertices, cube.faces, "reconstruction", cube.vertices, open, "asset", 16);
  CHECK_FALSE(r.computed);
  CHECK(r.reason == "asset not closed: 4 boundary edges");
  // A real mesh file: the chicken OBJ is an open surface.
  const MeshArrays chicken =
      extract_mesh_arrays(read_mesh(test::data_path("real/chicken/chicken.obj")).mesh);
  const std::string problem = closed_surface_problem(chicken.vertices, chicken.faces);
  CHECK_FALSE(problem.empty());
  MatrixX3iR twice(24, 3);
  twice << cube.faces, cube.faces;
  CHECK(closed_surface_problem(cube.vertices, twice).rfind("not a manifold surface", 0) == 0);
  CHECK_THROWS_AS(voxel_iou(cube.vertices, cube.faces, "a", cube.vertices, cube.faces, "b", 1),
                  Error);
}
