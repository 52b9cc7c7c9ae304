#include "geometry/camera.h"

#include <Eigen/Geometry>

namespace meshinv {
namespace {

template <class Scalar>
using Vector3 = Eigen::Matrix<Scalar, 3, 1>;

// The (1, −1, −1) flip to NDC.
template <class Scalar>
Vector3<Scalar> flip_to_ndc(const Vector3<Scalar>& v) {
  return {v.x(), -v.y(), -v.z()};
}

template <class Scalar>
Eigen::Matrix<Scalar, 4, 1> effective_quaternion(const Eigen::Matrix<Scalar, 4, 1>& q,
                                                 QuaternionMode mode) {
  return mode == QuaternionMode::raw ? q : Eigen::Matrix<Scalar, 4, 1>(q / q.norm());
}

// 3×3 matrix of the linear map v ↦ qrot(q, v).
template <class Scalar>
Eigen::Matrix<Scalar, 3, 3> qrot_matrix(const Eigen::Matrix<Scalar, 4, 1>& q) {
  Eigen::Matrix<Scalar, 3, 3> m;
  for (int c = 0; c < 3; ++c) m.col(c) = qrot<Scalar>(q, Vector3<Scalar>::Unit(c));
  return m;
}

}  // namespace

template <class Scalar>
WeakPerspectiveCamera<Scalar> WeakPerspectiveCamera<Scalar>::from_vector(const Vector7& p) {
  WeakPerspectiveCamera camera;
  camera.scale = p[0];
  camera.tx = p[1];
  camera.ty = p[2];
  camera.quaternion = p.template tail<4>();
  return camera;
}

template <class Scalar>
typename WeakPerspectiveCamera<Scalar>::Vector7 WeakPerspectiveCamera<Scalar>::to_vector() const {
  Vector7 p;
  p << scale, tx, ty, quaternion;
  return p;
}

template <class Scalar>
Eigen::Matrix<Scalar, 3, 1> qrot(const Eigen::Matrix<Scalar, 4, 1>& q,
                                 const Eigen::Matrix<Scalar, 3, 1>& v) {
  const Vector3<Scalar> qv = q.template tail<3>();
  const Vector3<Scalar> uv = qv.cross(v);
  return v + Scalar(2) * (q[0] * uv + qv.cross(uv));
}

template <class Scalar>
VerticesT<Scalar> project(const WeakPerspectiveCamera<Scalar>& camera,
                          const VerticesT<Scalar>& vertices, QuaternionMode mode) {
  const Eigen::Matrix<Scalar, 3, 3> m =
      qrot_matrix<Scalar>(effective_quaternion(camera.quaternion, mode)) * camera.scale;
  VerticesT<Scalar> ndc(vertices.rows(), 3);
  const Vector3<Scalar> t(camera.tx, camera.ty, Scalar(0));
  for (Eigen::Index i = 0; i < vertices.rows(); ++i) {
    ndc.row(i) = flip_to_ndc<Scalar>(m * vertices.row(i).transpose() + t).transpose();
  }
  return ndc;
}

template <class Scalar>
ProjectionGradient<Scalar> project_backward(const WeakPerspectiveCamera<Scalar>& camera,
                                            const VerticesT<Scalar>& vertices,
                                            const VerticesT<Scalar>& ndc_gradient,
                                            QuaternionMode mode) {
  const Eigen::Matrix<Scalar, 4, 1> q = effective_quaternion(camera.quaternion, mode);
  const Scalar w = q[0];
  const Vector3<Scalar> qv = q.template tail<3>();
  const Eigen::Matrix<Scalar, 3, 3> m = qrot_matrix<Scalar>(q);
  const Scalar s = camera.scale;

  ProjectionGradient<Scalar> grad{VerticesT<Scalar>(vertices.rows(), 3),
                                  Eigen::Matrix<Scalar, 7, 1>::Zero()};
  Eigen::Matrix<Scalar, 4, 1> grad_q = Eigen::Matrix<Scalar, 4, 1>::Zero();
  for (Eigen::Index i = 0; i < vertices.rows(); ++i) {
    const Vector3<Scalar> g = flip_to_ndc<Scalar>(ndc_gradient.row(i).transpose());  // w.r.t. X_cam
    const Vector3<Scalar> x = vertices.row(i).transpose();
    const Vector3<Scalar> v = s * x;
    grad.vertices.row(i) = (s * (m.transpose() * g)).transpose();
    grad.camera[0] += g.dot(m * x);
    grad.camera[1] += g.x();
    grad.camera[2] += g.y();
    // qrot = v + 2w(q⃗ × v) + 2(q⃗(q⃗·v) − v|q⃗|²).
    grad_q[0] += Scalar(2) * g.dot(qv.cross(v));
    grad_q.template tail<3>() +=
        Scalar(2) * (w * v.cross(g) + qv.dot(v) * g + qv.dot(g) * v - Scalar(2) * v.dot(g) * qv);
  }
  if (mode == QuaternionMode::normalized) {
    const Scalar norm = camera.quaternion.norm();
    grad_q = (grad_q - q * q.dot(grad_q)) / norm;
  }
  grad.camera.template tail<4>() = grad_q;
  return grad;
}

#define MESHINV_INSTANTIATE_CAMERA(Scalar)                                                      \
  template struct WeakPerspectiveCamera<Scalar>;                                                \
  template Eigen::Matrix<Scalar, 3, 1> qrot<Scalar>(const Eigen::Matrix<Scalar, 4, 1>&,         \
                                                    const Eigen::Matrix<Scalar, 3, 1>&);        \
  template VerticesT<Scalar> project<Scalar>(const WeakPerspectiveCamera<Scalar>&,              \
                                             const VerticesT<Scalar>&, QuaternionMode);         \
  template ProjectionGradient<Scalar> project_backward<Scalar>(                                 \
      const WeakPerspectiveCamera<Scalar>&, const VerticesT<Scalar>&, const VerticesT<Scalar>&, \
      QuaternionMode);

MESHINV_INSTANTIATE_CAMERA(float)
MESHINV_INSTANTIATE_CAMERA(double)

}  // namespace meshinv
