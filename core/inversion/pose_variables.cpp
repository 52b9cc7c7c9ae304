#include "core/inversion/pose_variables.h"

#include "core/inversion/inversion_options.h"

namespace meshinv::inversion {

PoseVariables::PoseVariables() {
  scale_.name = "scale";
  scale_.resize({1, 1, 1, 1});
  translation_.name = "translation";
  translation_.resize({1, 3, 1, 1});
  quaternion_.name = "rotation";
  quaternion_.resize({1, 4, 1, 1});
}

WeakPerspectiveCamera<float> PoseVariables::camera() const {
  WeakPerspectiveCamera<float> camera;
  camera.scale = scale_.value.data()[0];
  camera.tx = translation_.value.data()[0];
  camera.ty = translation_.value.data()[1];
  camera.quaternion = Eigen::Map<const Eigen::Vector4f>(quaternion_.value.data());
  return camera;
}

void PoseVariables::set(const WeakPerspectiveCamera<float>& camera) {
  scale_.value.data()[0] = camera.scale;
  translation_.value.data()[0] = camera.tx;
  translation_.value.data()[1] = camera.ty;
  translation_.value.data()[2] = 0;
  Eigen::Map<Eigen::Vector4f>(quaternion_.value.data()) = camera.quaternion;
}

void PoseVariables::set_gradient(const Eigen::Matrix<float, 7, 1>& camera_gradient) {
  scale_.gradient.data()[0] = camera_gradient[0];
  translation_.gradient.data()[0] = camera_gradient[1];
  translation_.gradient.data()[1] = camera_gradient[2];
  translation_.gradient.data()[2] = 0;  // the translation's z has no effect (§3)
  quaternion_.gradient.flat() = camera_gradient.tail<4>();
}

nn::AdamOptions inversion_adam_options() {
  nn::AdamOptions options;
  options.beta1 = kAdamBeta1;
  options.beta2 = kAdamBeta2;
  return options;
}

}  // namespace meshinv::inversion
