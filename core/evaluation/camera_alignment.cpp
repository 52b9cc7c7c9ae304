#include "core/evaluation/camera_alignment.h"

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "geometry/error.h"

namespace meshinv::evaluation {

MatrixX3fR align_by_cameras(const MatrixX3fR& vertices,
                            const WeakPerspectiveCamera<float>& reconstruction_camera,
                            QuaternionMode reconstruction_mode,
                            const WeakPerspectiveCamera<float>& reference_camera) {
  const Eigen::Vector4d q = reference_camera.quaternion.cast<double>();
  if (!(std::abs(double(reference_camera.scale)) > 0) || !(q.norm() > 0)) {
    throw Error("the reference camera has a zero scale or quaternion");
  }
  const Eigen::Matrix3d rotation =
      Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  // project() ends with the flip (1, −1, −1); undo it to get X_cam.
  const MatrixX3fR ndc = project(reconstruction_camera, vertices, reconstruction_mode);
  const Eigen::Vector3d translation(reference_camera.tx, reference_camera.ty, 0);
  MatrixX3fR aligned(vertices.rows(), 3);
  for (Eigen::Index v = 0; v < vertices.rows(); ++v) {
    const Eigen::Vector3d camera_space(ndc(v, 0), -double(ndc(v, 1)), -double(ndc(v, 2)));
    aligned.row(v) =
        (rotation.transpose() * (camera_space - translation) / double(reference_camera.scale))
            .cast<float>()
            .transpose();
  }
  return aligned;
}

}  // namespace meshinv::evaluation
