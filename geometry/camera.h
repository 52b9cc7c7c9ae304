#pragma once
// Weak-perspective camera in the CMR / ConvMesh convention (method-reference §3):
// X_cam = qrot(q, s·X) + (tx, ty, 0), then X_ndc = X_cam ⊙ (1, −1, −1); NDC x right, y up,
// larger z nearer. Instantiated for float (the product) and double (finite-difference tests).
#include <Eigen/Core>

namespace meshinv {

// How the quaternion enters qrot. The reference optimises q raw and never renormalises it, so qrot
// then scales and shears as |q| drifts (method-reference §3, §11.3): `raw` reproduces that;
// `normalized` uses q/|q|, with the gradient through the normalisation.
enum class QuaternionMode { raw, normalized };

template <class Scalar>
struct WeakPerspectiveCamera {
  using Vector4 = Eigen::Matrix<Scalar, 4, 1>;
  using Vector7 = Eigen::Matrix<Scalar, 7, 1>;

  Scalar scale = 1;
  Scalar tx = 0, ty = 0;
  Vector4 quaternion = Vector4(1, 0, 0, 0);  // (w, x, y, z), Hamilton convention

  // The reference's 7-vector [s, tx, ty, qw, qx, qy, qz].
  static WeakPerspectiveCamera from_vector(const Vector7& p);
  Vector7 to_vector() const;
};

template <class Scalar>
using VerticesT = Eigen::Matrix<Scalar, Eigen::Dynamic, 3, Eigen::RowMajor>;

// qrot(q, v) = v + 2(w·(q⃗ × v) + q⃗ × (q⃗ × v)): a rotation when |q| = 1 (method-reference §3).
template <class Scalar>
Eigen::Matrix<Scalar, 3, 1> qrot(const Eigen::Matrix<Scalar, 4, 1>& q,
                                 const Eigen::Matrix<Scalar, 3, 1>& v);

// NDC positions (#V by 3) of `vertices` (#V by 3).
template <class Scalar>
VerticesT<Scalar> project(const WeakPerspectiveCamera<Scalar>& camera,
                          const VerticesT<Scalar>& vertices,
                          QuaternionMode mode = QuaternionMode::raw);

template <class Scalar>
struct ProjectionGradient {
  VerticesT<Scalar> vertices;          // #V by 3
  Eigen::Matrix<Scalar, 7, 1> camera;  // w.r.t. [s, tx, ty, qw, qx, qy, qz]
};

// Vector–Jacobian product of `project`: gradients w.r.t. the vertices and the camera parameters for
// the NDC gradient `ndc_gradient` (#V by 3; pass zero z where depth gets no gradient).
template <class Scalar>
ProjectionGradient<Scalar> project_backward(const WeakPerspectiveCamera<Scalar>& camera,
                                            const VerticesT<Scalar>& vertices,
                                            const VerticesT<Scalar>& ndc_gradient,
                                            QuaternionMode mode = QuaternionMode::raw);

// NDC of the centre of pixel (col, row) in a width × height image (method-reference §3):
// x = (2·col + 1 − W)/W, y = (H − 2·row − 1)/H.
inline Eigen::Vector2f pixel_center_ndc(int col, int row, int width, int height) {
  // Multiplied by the reciprocal (exact for powers of two): the renderer calls this per pixel.
  return {float(2 * col + 1 - width) * (1.0f / float(width)),
          float(height - 2 * row - 1) * (1.0f / float(height))};
}

}  // namespace meshinv
