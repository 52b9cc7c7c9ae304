#pragma once
// Instance normalisation without affine parameters (InstanceNorm2d(affine=False), the PatchGAN's
// norm, method-reference §2.3): each sample's channel plane is normalised by its own mean and
// biased variance, in training and at inference alike (no running statistics).
#include "core/nn/tensor.h"

namespace meshinv::nn {

class InstanceNorm {
 public:
  // x: N × C × H × W → y (same shape); caches x̂ and the per-plane 1/σ.
  void forward(const Tensor& x, Tensor& y);
  // Input gradient for dy, through the per-plane statistics.
  void backward(const Tensor& dy, Tensor& dx) const;

 private:
  Tensor normalized_;
  Eigen::VectorXf inverse_std_;
};

}  // namespace meshinv::nn
