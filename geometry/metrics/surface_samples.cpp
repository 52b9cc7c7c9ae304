#include "geometry/metrics/surface_samples.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "geometry/error.h"

namespace meshinv::metrics {
namespace {

Eigen::Vector3d corner(const MatrixX3fR& vertices, const MatrixX3iR& faces, Eigen::Index f, int k) {
  return vertices.row(faces(f, k)).cast<double>().transpose();
}

double face_area(const MatrixX3fR& vertices, const MatrixX3iR& faces, Eigen::Index f) {
  const Eigen::Vector3d a = corner(vertices, faces, f, 0);
  return 0.5 * (corner(vertices, faces, f, 1) - a).cross(corner(vertices, faces, f, 2) - a).norm();
}

}  // namespace

double surface_area(const MatrixX3fR& vertices, const MatrixX3iR& faces) {
  double area = 0;
  for (Eigen::Index f = 0; f < faces.rows(); ++f) area += face_area(vertices, faces, f);
  return area;
}

Eigen::MatrixX3d sample_surface(const MatrixX3fR& vertices, const MatrixX3iR& faces, int count,
                                std::uint64_t seed) {
  if (count < 1) throw Error("the number of surface samples must be at least 1");
  std::vector<double> cumulative(size_t(faces.rows()));
  double total = 0;
  for (Eigen::Index f = 0; f < faces.rows(); ++f) {
    const double area = face_area(vertices, faces, f);
    total += std::isfinite(area) ? area : 0.0;
    cumulative[size_t(f)] = total;
  }
  if (!(total > 0) || !std::isfinite(total)) {
    throw Error("cannot sample a surface of zero area (" + std::to_string(faces.rows()) +
                " faces)");
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  Eigen::MatrixX3d points(count, 3);
  for (int i = 0; i < count; ++i) {
    const double pick = uniform(rng) * total;
    const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), pick);
    const Eigen::Index f = std::min<Eigen::Index>(it - cumulative.begin(), faces.rows() - 1);
    // u = 1 − √r1, v = √r1·(1 − r2), w = √r1·r2 is uniform over the triangle.
    const double r1 = std::sqrt(uniform(rng)), r2 = uniform(rng);
    points.row(i) =
        ((1 - r1) * corner(vertices, faces, f, 0) + r1 * (1 - r2) * corner(vertices, faces, f, 1) +
         r1 * r2 * corner(vertices, faces, f, 2))
            .transpose();
  }
  return points;
}

}  // namespace meshinv::metrics
