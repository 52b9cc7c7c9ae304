#include "geometry/local_frames.h"

#include <doctest/doctest.h>

#include "geometry/template_sphere.h"
#include "tests/test_support.h"

using namespace meshinv;

TEST_CASE("local frames are radial, tangent and bitangent with zero tangents at the poles") {
  const MatrixX3fR v = extract_mesh_arrays(make_template_sphere(16)).vertices;
  const LocalFrames frames = compute_local_frames(v);
  int poles = 0;
  for (int i = 0; i < v.rows(); ++i) {
    CHECK((frames.normal.row(i) - v.row(i).normalized()).norm() < 1e-6f);
    if (std::abs(v(i, 1)) == 1.0f) {
      ++poles;
      CHECK(frames.tangent.row(i).norm() == 0.0f);
      CHECK(frames.bitangent.row(i).norm() == 0.0f);
      continue;
    }
    CHECK(frames.tangent.row(i).norm() == doctest::Approx(1.0f));
    CHECK(std::abs(frames.tangent.row(i).dot(frames.normal.row(i))) < 1e-6f);
    CHECK(std::abs(frames.bitangent.row(i).dot(frames.tangent.row(i))) < 1e-6f);
    CHECK(frames.tangent(i, 1) == 0.0f);  // horizontal: n × up
  }
  CHECK(poles == 2);
}

TEST_CASE("local frame at +x has t = +z (decreasing u) and b = -y (south), as the reference") {
  MatrixX3fR v(3, 3);
  v << 0, -1, 0, 1, 0, 0, 0, 1, 0;
  const LocalFrames frames = compute_local_frames(v);
  CHECK((frames.tangent.row(1) - Eigen::RowVector3f(0, 0, 1)).norm() < 1e-6f);
  CHECK((frames.bitangent.row(1) - Eigen::RowVector3f(0, -1, 0)).norm() < 1e-6f);
}

TEST_CASE("frame displacements and their adjoint are transposes") {
  const MatrixX3fR v = extract_mesh_arrays(make_template_sphere(16)).vertices;
  const LocalFrames frames = compute_local_frames(v);
  std::vector<int> ids;
  for (int i = 0; i < v.rows(); i += 3) ids.push_back(i);
  const Eigen::MatrixXf coefficients = Eigen::MatrixXf::Random(Eigen::Index(ids.size()), 3);
  const MatrixX3fR upstream = MatrixX3fR::Random(Eigen::Index(ids.size()), 3);
  const double lhs = (frame_displacements(frames, ids, coefficients).cast<double>().array() *
                      upstream.cast<double>().array())
                         .sum();
  const double rhs = (frame_displacements_adjoint(frames, ids, upstream).cast<double>().array() *
                      coefficients.cast<double>().array())
                         .sum();
  CHECK(lhs == doctest::Approx(rhs).epsilon(1e-6));
}
