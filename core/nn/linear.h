#pragma once
// Fully connected layer y = x·Wᵀ + b (PyTorch's nn.Linear, same weight layout).
#include <vector>

#include "core/nn/tensor.h"

namespace meshinv::nn {

class Linear {
 public:
  // weight: out × in (stored out × in × 1 × 1), bias: out (absent when `with_bias` is false).
  // Weights start at zero: they are loaded or initialised by the owner.
  Linear(const std::string& name, int in_features, int out_features, bool with_bias = true);

  // x: N × in (any N × C × H × W with C·H·W = in) → y: N × out × 1 × 1. Caches &x for backward.
  void forward(const Tensor& x, Tensor& y);
  // For the output gradient dy (N × out): writes the input gradient into *dx (skipped when
  // null; shaped like the forward input) and, when `weight_gradients`, adds dL/dW and dL/db to
  // the parameters' gradients.
  void backward(const Tensor& dy, Tensor* dx, bool weight_gradients);

  int in_features() const { return in_; }
  int out_features() const { return out_; }
  std::vector<Parameter*> parameters();

  Parameter weight, bias;

 private:
  int in_, out_;
  bool with_bias_;
  const Tensor* input_ = nullptr;
};

}  // namespace meshinv::nn
