#include "core/dataset/random_view.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "geometry/error.h"

namespace meshinv::dataset {
namespace {

Eigen::Quaternionf about(const Eigen::Vector3f& axis, float degrees) {
  return Eigen::Quaternionf(Eigen::AngleAxisf(degrees * float(M_PI) / 180.0f, axis));
}

Eigen::Vector4f wxyz(const Eigen::Quaternionf& q) { return {q.w(), q.x(), q.y(), q.z()}; }

}  // namespace

Eigen::Vector4f upright_side_quaternion() {
  return wxyz(about(Eigen::Vector3f::UnitZ(), 90) * about(Eigen::Vector3f::UnitY(), -90));
}

Eigen::Vector4f view_quaternion(float azimuth_degrees, float elevation_degrees) {
  const Eigen::Vector4f u = upright_side_quaternion();
  const Eigen::Quaternionf upright(u[0], u[1], u[2], u[3]);
  // Camera y is the picture's vertical (pointing down, method-reference §3), so turning about it
  // spins the object about its up axis; turning about camera x by +el tilts its top towards us.
  return wxyz((about(Eigen::Vector3f::UnitX(), elevation_degrees) *
               about(Eigen::Vector3f::UnitY(), azimuth_degrees) * upright)
                  .normalized());
}

View sample_view(const MatrixX3fR& vertices, const ViewSampling& sampling, std::mt19937& rng) {
  if (vertices.rows() == 0) throw Error("cannot place a camera on a mesh without vertices");
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  View view;
  view.azimuth_degrees = 360.0f * unit(rng);
  view.elevation_degrees =
      sampling.elevation_min_degrees +
      (sampling.elevation_max_degrees - sampling.elevation_min_degrees) * unit(rng);
  view.camera.quaternion = view_quaternion(view.azimuth_degrees, view.elevation_degrees);
  view.camera.scale = 1;
  const MatrixX3fR unit_ndc = project(view.camera, vertices);
  const Eigen::Vector2f low = unit_ndc.leftCols<2>().colwise().minCoeff().transpose();
  const Eigen::Vector2f high = unit_ndc.leftCols<2>().colwise().maxCoeff().transpose();
  const float half_side = 0.5f * (high - low).maxCoeff();
  if (!(half_side > 0)) throw Error("mesh projects to a point: cannot frame it");
  const float fill = sampling.fill_min + (sampling.fill_max - sampling.fill_min) * unit(rng);
  view.camera.scale = fill / half_side;
  // NDC spans [−1, 1]: the box (centre c, half sizes h, both scaled) may move by up to
  // 1 − margin − h either way.
  const Eigen::Vector2f centre = 0.5f * (low + high) * view.camera.scale;
  const Eigen::Vector2f half = 0.5f * (high - low) * view.camera.scale;
  Eigen::Vector2f offset;
  for (int k = 0; k < 2; ++k) {
    const float room = std::max(0.0f, 1.0f - sampling.margin - half[k]);
    offset[k] = -centre[k] + room * (2.0f * unit(rng) - 1.0f);
  }
  // NDC = camera ⊙ (1, −1): the camera's ty moves the picture down.
  view.camera.tx = offset.x();
  view.camera.ty = -offset.y();
  return view;
}

}  // namespace meshinv::dataset
