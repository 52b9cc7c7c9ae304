#pragma once
// The camera as both inversions optimise it (method-reference §3, §6): Adam variables shaped as
// the reference's parameters, scale 1, translation 3 (its z has no effect and stays 0) and
// quaternion 4, with the conversions to and from a WeakPerspectiveCamera and its 7-vector
// gradient.
#include <vector>

#include "core/nn/adam.h"
#include "core/nn/tensor.h"
#include "geometry/camera.h"

namespace meshinv::inversion {

class PoseVariables {
 public:
  PoseVariables();
  // The camera of the variables' values (the quaternion as held, not normalised).
  WeakPerspectiveCamera<float> camera() const;
  void set(const WeakPerspectiveCamera<float>& camera);
  // Sets the variables' gradients from dL/d[s, tx, ty, qw, qx, qy, qz].
  void set_gradient(const Eigen::Matrix<float, 7, 1>& camera_gradient);
  // Scale, translation, quaternion: what the pose's Adam updates.
  std::vector<nn::Parameter*> parameters() { return {&scale_, &translation_, &quaternion_}; }

 private:
  nn::Parameter scale_, translation_, quaternion_;
};

// Adam's options for the pose and z (method-reference §6): betas (kAdamBeta1, kAdamBeta2); the
// learning rate is set per stage.
nn::AdamOptions inversion_adam_options();

}  // namespace meshinv::inversion
