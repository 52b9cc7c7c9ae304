#pragma once
// ConvMesh's `ResBlockUp(cin, cout)` (method-reference §2.1; despite the name it does not
// upsample): conv3×3(cin→cm) → CBN → LeakyReLU(0.2) → conv3×3(cm→cout) → CBN → LeakyReLU(0.2),
// plus a shortcut (1×1 conv when cin ≠ cout, else identity), cm = min(cin, cout). Convolutions
// have no bias and pad replicate in x, zero in y. The spectral norm of the reference is folded
// into the stored kernels (§9).
#include <optional>
#include <vector>

#include "core/nn/conditional_batch_norm.h"
#include "core/nn/conv2d.h"
#include "core/nn/state_dict.h"

namespace meshinv::prior {

class ResBlockUp {
 public:
  ResBlockUp(const std::string& name, int in_channels, int out_channels, int code_dim);

  // x: N × cin × H × W, code: N × code_dim → y: N × cout × H × W. x and code must stay alive
  // and unchanged until backward.
  void forward(const nn::Tensor& x, const nn::Tensor& code, nn::Tensor& y);
  // For dy: writes dx, adds the code gradient into code_gradient and, with `weight_gradients`,
  // the parameter gradients.
  void backward(const nn::Tensor& dy, nn::Tensor& dx, nn::Tensor& code_gradient,
                bool weight_gradients);

  void set_training(bool training);
  std::vector<nn::Parameter*> parameters();
  void append_state(std::vector<nn::StateEntry>& entries);
  std::vector<nn::Conv2d*> convolutions();
  int out_channels() const { return out_; }

  nn::Conv2d conv1, conv2;
  nn::ConditionalBatchNorm norm1, norm2;
  std::optional<nn::Conv2d> shortcut;

 private:
  int in_, out_;
  // conv1 output, CBN1 → LeakyReLU, conv2 output, CBN2 → LeakyReLU. Where a convolution fuses
  // CBN → LeakyReLU into its store (inference mode, Winograd layers), its output and (for conv2)
  // the activation are not kept.
  nn::Tensor hidden1_, activated1_, hidden2_, activated2_;
  nn::Tensor gradient_a_, gradient_b_;
};

}  // namespace meshinv::prior
