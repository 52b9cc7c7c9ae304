#pragma once
// A spectral norm attached to a convolution for training (torch.nn.utils.spectral_norm,
// method-reference §2.1, §2.2, §9): the trainable tensor is W_orig with the power-iteration
// vectors u, v; before each forward the convolution's weight becomes W_orig/σ, and after each
// backward the convolution's weight gradient is carried over to W_orig.
#include <cstdint>
#include <random>
#include <vector>

#include "core/nn/conv2d.h"
#include "core/nn/spectral_norm.h"
#include "core/nn/state_dict.h"

namespace meshinv::train {

class SpectralNormBinding {
 public:
  // W_orig starts as the convolution's current weight; u and v as normalised N(0, 1) draws (as
  // PyTorch's spectral_norm does). `conv` must outlive the binding.
  SpectralNormBinding(nn::Conv2d& conv, std::mt19937& rng);

  // conv.weight = W_orig/σ; in training, one power iteration of u, v first (PyTorch runs one
  // per training-mode forward).
  void prepare(bool training);
  // W_orig.gradient += dL/dW_orig for the conv's weight gradient dL/dW, which is then zeroed.
  void collect_gradient();

  nn::Conv2d& conv() { return conv_; }
  nn::Parameter& weight_orig() { return norm_.weight_orig; }
  // weight_orig, weight_u, weight_v, under the reference's names.
  void append_state(std::vector<nn::StateEntry>& entries);

 private:
  nn::Conv2d& conv_;
  nn::SpectralNorm norm_;
};

}  // namespace meshinv::train
