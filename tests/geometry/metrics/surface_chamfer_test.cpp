#include "geometry/metrics/surface_chamfer.h"

#include <doctest/doctest.h>

#include "geometry/error.h"
#include "geometry/mesh_io.h"
#include "geometry/metrics/surface_distance.h"
#include "geometry/metrics/surface_samples.h"
#include "tests/geometry/metrics/metric_meshes.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::metrics;

TEST_CASE("surface samples lie on the faces, follow the area and repeat with the seed") {
  // Two triangles in z = 0: the first of area 0.5, the second of area 1.5.
  MatrixX3fR v(5, 3);
  v << 0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 0, 0, 2, 3, 0;
  MatrixX3iR f(2, 3);
  f << 0, 1, 2, 1, 3, 4;
  CHECK(surface_area(v, f) == doctest::Approx(2.0));
  const Eigen::MatrixX3d p = sample_surface(v, f, 20000, 7);
  CHECK(p.col(2).cwiseAbs().maxCoeff() == 0.0);
  int in_first = 0;
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    const bool first = p(i, 0) >= 0 && p(i, 1) >= 0 && p(i, 0) + p(i, 1) <= 1 + 1e-12;
    const bool second = p(i, 0) >= 1 - 1e-12 && p(i, 0) <= 2 + 1e-12 &&
                        p(i, 1) <= 3 * (p(i, 0) - 1) + 1e-9 && p(i, 1) >= -1e-12;
    CHECK((first || second));
    in_first += first;
  }
  CHECK(double(in_first) / 20000 == doctest::Approx(0.25).epsilon(0.05));
  CHECK(sample_surface(v, f, 50, 7) == sample_surface(v, f, 50, 7));
  CHECK(sample_surface(v, f, 50, 7) != sample_surface(v, f, 50, 8));
  MatrixX3fR flat = v;
  flat.col(1).setZero();
  CHECK_THROWS_AS(sample_surface(flat, f, 10, 0), Error);
}

TEST_CASE("point-to-surface distances: hand-computed cases to a face, an edge and a vertex") {
  MatrixX3fR v(3, 3);
  v << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  MatrixX3iR f(1, 3);
  f << 0, 1, 2;
  const SurfaceDistance distance(v, f);
  Eigen::MatrixX3d q(4, 3);
  q << 0.2, 0.2, 0.5,  // above the face: 0.5
      2, 0, 0,         // beyond vertex (1, 0, 0): 1
      -1, -1, 0,       // beyond the origin: √2
      1, 1, 0;         // beyond the hypotenuse x + y = 1: 1/√2
  const Eigen::VectorXd d = distance.squared_distances(q);
  CHECK(d[0] == doctest::Approx(0.25));
  CHECK(d[1] == doctest::Approx(1.0));
  CHECK(d[2] == doctest::Approx(2.0));
  CHECK(d[3] == doctest::Approx(0.5));
  MatrixX3fR line = v;
  line.row(2) << 2, 0, 0;
  CHECK_THROWS_AS(SurfaceDistance(line, f), Error);
}

TEST_CASE("Chamfer-L2 and F-score from distances: hand-computed") {
  Eigen::VectorXd a(4), b(2);
  a << 0, 1e-4, 9e-4, 1e-2;  // distances 0, 0.01, 0.03, 0.1
  b << 0, 0;
  const SurfaceComparison c = compare_surface_distances(a, b, {0.02, 0.05});
  CHECK(c.a_to_b == doctest::Approx(0.01101 / 4));
  CHECK(c.b_to_a == 0);
  CHECK(c.chamfer_l2 == doctest::Approx(0.01101 / 4));
  REQUIRE(c.fscores.size() == 2);
  CHECK(c.fscores[0].precision == 0.5);  // 0 and 0.01 are within 0.02
  CHECK(c.fscores[0].recall == 1.0);
  CHECK(c.fscores[0].fscore == doctest::Approx(2 * 0.5 / 1.5));
  CHECK(c.fscores[1].precision == 0.75);
  CHECK_THROWS_AS(compare_surface_distances(a, b, {0.0}), Error);
}

TEST_CASE("surface comparison of a unit cube and a copy shifted by 0.01") {
  const MeshArrays cube = test::unit_cube();
  MatrixX3fR shifted = cube.vertices;
  shifted.col(2).array() += 0.01f;
  SurfaceComparisonOptions options;
  options.samples = 6000;
  options.thresholds = {0.005, 0.02};
  const SurfaceComparison c =
      compare_surfaces(cube.vertices, cube.faces, shifted, cube.faces, options);
  // The top and bottom (1/3 of the area) are 0.01 away; the sides nearly touch.
  CHECK(c.a_to_b == doctest::Approx(1e-4 / 3).epsilon(0.1));
  CHECK(c.b_to_a == doctest::Approx(1e-4 / 3).epsilon(0.1));
  CHECK(c.fscores[1].fscore == 1.0);
  CHECK(c.fscores[0].fscore == doctest::Approx(2.0 / 3).epsilon(0.05));
}

TEST_CASE("surface comparison of a real mesh (the chicken OBJ) with itself and a moved copy") {
  const MeshFile file = read_mesh(test::data_path("real/chicken/chicken.obj"));
  const MeshArrays chicken = extract_mesh_arrays(file.mesh);
  SurfaceComparisonOptions options;
  options.samples = 3000;
  const SurfaceComparison same =
      compare_surfaces(chicken.vertices, chicken.faces, chicken.vertices, chicken.faces, options);
  CHECK(same.chamfer_l2 < 1e-10);
  for (const FscoreAt& f : same.fscores) CHECK(f.fscore == 1.0);
  const float extent =
      (chicken.vertices.colwise().maxCoeff() - chicken.vertices.colwise().minCoeff()).maxCoeff();
  MatrixX3fR moved = chicken.vertices;
  moved.col(0).array() += 0.05f * extent;
  const SurfaceComparison apart =
      compare_surfaces(chicken.vertices, chicken.faces, moved, chicken.faces, options);
  // No point is farther from the moved copy than the move itself.
  CHECK(apart.chamfer_l2 > 0);
  CHECK(apart.chamfer_l2 <= 2 * std::pow(0.05 * extent, 2) * 1.0001);
}
