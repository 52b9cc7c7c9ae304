#pragma once
// Conditional batch normalisation (method-reference §2.1, `CBN`): BatchNorm without affine
// parameters, then a per-sample, per-channel scale and shift predicted from a code w:
// y = x̂·(1 + γ(w)) + β(w), with γ and β Linear layers (`fc_gamma`, `fc_beta`).
#include <vector>

#include "core/nn/batch_norm.h"
#include "core/nn/linear.h"
#include "core/nn/winograd3x3.h"

namespace meshinv::nn {

class ConditionalBatchNorm {
 public:
  // Weight names: `<name>.norm.running_{mean,var}`, `<name>.fc_gamma.*`, `<name>.fc_beta.*`.
  ConditionalBatchNorm(const std::string& name, int channels, int code_size);

  // x: N × C × H × W, code: N × code_size → y (shape of x). x and code must stay alive and
  // unchanged until backward.
  void forward(const Tensor& x, const Tensor& code, Tensor& y);
  // Writes dx and *adds* the code's gradient into code_gradient (N × code_size, which the caller
  // zeroes once: every CBN of a network adds to it). With `weight_gradients`, also the Linear
  // layers' parameter gradients.
  void backward(const Tensor& dy, Tensor& dx, Tensor& code_gradient, bool weight_gradients);
  // Inference mode, fused into the convolution that produces x (Conv2d::fuses_epilogue, x of
  // `shape`): computes γ(code) and β(code) and returns the epilogue that applies this CBN, then
  // LeakyReLU(slope), then adds `residual` (when not null) as the convolution stores x. Backward
  // then works as after forward() and LeakyReLU.
  WinogradEpilogue leaky_relu_epilogue(const Tensor& code, const Shape& shape, float slope,
                                       const Tensor* residual);
  // backward() of LeakyReLU(slope) ∘ CBN: dy is the gradient of the activation. In training its
  // output (`activated`, the same sign as its input) tells where the slope applies. After an
  // inference-mode forward, one pass over the tensors instead of five (the inversion's case),
  // which recomputes the activation's input from x̂ instead of reading `activated` (a fused
  // forward that adds a residual keeps no activation).
  void leaky_relu_backward(const Tensor& activated, const Tensor& dy, float slope, Tensor& dx,
                           Tensor& code_gradient, bool weight_gradients);

  std::vector<Parameter*> parameters();
  void set_training(bool training) { norm.training = training; }

  BatchNorm norm;
  Linear fc_gamma, fc_beta;

 private:
  Tensor gamma_, beta_;                         // N × C
  Tensor scale_;                                // 1 + γ, N × C (fused forward)
  Tensor gamma_gradient_, beta_gradient_;       // N × C
  Tensor normalized_gradient_, code_gradient_;  // dL/dx̂ (N × C × H × W), one layer's dL/dw
  Tensor activation_gradient_;                  // dL/dCBN output (training-mode path)

  // The code's and the Linear layers' gradients from γ's and β's.
  void code_backward(Tensor& code_gradient, bool weight_gradients);
};

}  // namespace meshinv::nn
