#include "geometry/unit_ball_fit.h"

#include <doctest/doctest.h>

#include <cmath>

using namespace meshinv;

TEST_CASE(
    "fitting into the unit ball centres the bounding box and scales the farthest vertex to 1") {
  MatrixX3fR vertices(3, 3);
  vertices << 2, 10, 0, 6, 10, 0, 4, 13, 0;  // box centre (4, 11.5, 0)
  fit_into_unit_ball(vertices);
  const float radius = std::sqrt(4.0f + 2.25f);  // (±2, −1.5): the two lower corners
  CHECK(vertices(0, 0) == doctest::Approx(-2.0f / radius));
  CHECK(vertices(0, 1) == doctest::Approx(-1.5f / radius));
  CHECK(vertices(2, 1) == doctest::Approx(1.5f / radius));
  CHECK(vertices.rowwise().norm().maxCoeff() == doctest::Approx(1.0f));

  MatrixX3fR point(2, 3);
  point << 1, 2, 3, 1, 2, 3;
  fit_into_unit_ball(point);  // nothing to scale: moved only
  CHECK(point.cwiseAbs().maxCoeff() == 0.0f);
}
