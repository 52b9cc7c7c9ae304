#include "core/prior/res_block_up.h"

#include <algorithm>

#include "core/nn/activations.h"

namespace meshinv::prior {
namespace {

nn::Conv2dOptions block_conv(int kernel) {
  nn::Conv2dOptions options;
  options.kernel_h = options.kernel_w = kernel;
  options.pad_h = options.pad_w = kernel / 2;
  options.mode_h = nn::PaddingMode::zeros;
  options.mode_w = nn::PaddingMode::replicate;  // `pad_fn` in x, conv padding (p, 0) in y
  options.bias = false;
  return options;
}

// Whether `conv` applies `norm` and the LeakyReLU after it as it stores its output: in inference
// mode, on the Winograd path. Elsewhere they run as separate passes.
bool fuses(const nn::Conv2d& conv, const nn::ConditionalBatchNorm& norm, const nn::Shape& input) {
  return !norm.norm.training && conv.fuses_epilogue(input);
}

}  // namespace

ResBlockUp::ResBlockUp(const std::string& name, int in_channels, int out_channels, int code_dim)
    : conv1(name + ".conv1", in_channels, std::min(in_channels, out_channels), block_conv(3)),
      conv2(name + ".conv2", std::min(in_channels, out_channels), out_channels, block_conv(3)),
      norm1(name + ".norm1", std::min(in_channels, out_channels), code_dim),
      norm2(name + ".norm2", out_channels, code_dim),
      in_(in_channels),
      out_(out_channels) {
  if (in_channels != out_channels)
    shortcut.emplace(name + ".shortcut", in_channels, out_channels, block_conv(1));
}

void ResBlockUp::forward(const nn::Tensor& x, const nn::Tensor& code, nn::Tensor& y) {
  const nn::Shape hidden = conv1.output_shape(x.shape());
  if (fuses(conv1, norm1, x.shape())) {
    const nn::WinogradEpilogue epilogue =
        norm1.leaky_relu_epilogue(code, hidden, nn::kLeakyReluSlope, nullptr);
    conv1.forward(x, activated1_, &epilogue);
  } else {
    conv1.forward(x, hidden1_);
    norm1.forward(hidden1_, code, activated1_);
    // In place: a positive slope keeps the sign, so backward reads the activation's output.
    nn::leaky_relu(activated1_, nn::kLeakyReluSlope, activated1_);
  }
  // The shortcut's output, or x, is the residual the second half adds to.
  const nn::Tensor* residual = &x;
  if (shortcut) {
    shortcut->forward(x, y);
    residual = &y;
  }
  if (fuses(conv2, norm2, hidden)) {
    const nn::WinogradEpilogue epilogue =
        norm2.leaky_relu_epilogue(code, conv2.output_shape(hidden), nn::kLeakyReluSlope, residual);
    conv2.forward(activated1_, y, &epilogue);
    return;
  }
  conv2.forward(activated1_, hidden2_);
  norm2.forward(hidden2_, code, activated2_);
  nn::leaky_relu(activated2_, nn::kLeakyReluSlope, activated2_);
  y.resize(activated2_.shape());
  y.flat() = activated2_.flat() + residual->flat();
}

void ResBlockUp::backward(const nn::Tensor& dy, nn::Tensor& dx, nn::Tensor& code_gradient,
                          bool weight_gradients) {
  // After a fused forward activated2_ is stale: the inference-mode CBN backward does not read it.
  norm2.leaky_relu_backward(activated2_, dy, nn::kLeakyReluSlope, gradient_b_, code_gradient,
                            weight_gradients);
  conv2.backward(gradient_b_, &gradient_a_, weight_gradients);
  norm1.leaky_relu_backward(activated1_, gradient_a_, nn::kLeakyReluSlope, gradient_b_,
                            code_gradient, weight_gradients);
  conv1.backward(gradient_b_, &dx, weight_gradients);
  if (shortcut) {
    shortcut->backward(dy, &gradient_a_, weight_gradients);
    dx.flat() += gradient_a_.flat();
  } else {
    dx.flat() += dy.flat();
  }
}

void ResBlockUp::set_training(bool training) {
  norm1.set_training(training);
  norm2.set_training(training);
}

std::vector<nn::Conv2d*> ResBlockUp::convolutions() {
  std::vector<nn::Conv2d*> result = {&conv1, &conv2};
  if (shortcut) result.push_back(&*shortcut);
  return result;
}

std::vector<nn::Parameter*> ResBlockUp::parameters() {
  std::vector<nn::Parameter*> result;
  for (nn::Conv2d* conv : convolutions()) {
    for (nn::Parameter* p : conv->parameters()) result.push_back(p);
  }
  for (nn::ConditionalBatchNorm* norm : {&norm1, &norm2}) {
    for (nn::Parameter* p : norm->parameters()) result.push_back(p);
  }
  return result;
}

void ResBlockUp::append_state(std::vector<nn::StateEntry>& entries) {
  // The reference's state-dict order (method-reference §9): conv1, conv2, norm1, norm2, shortcut.
  const auto conv = [&](nn::Conv2d& c) {
    const nn::Shape s = c.weight.value.shape();
    entries.push_back({c.weight.name, &c.weight.value, {s.n, s.c, s.h, s.w}});
  };
  const auto norm = [&](nn::ConditionalBatchNorm& n) {
    const int64_t channels = n.norm.channels(), code = n.fc_gamma.in_features();
    entries.push_back({n.norm.running_mean_name, &n.norm.running_mean, {channels}});
    entries.push_back({n.norm.running_var_name, &n.norm.running_var, {channels}});
    for (nn::Linear* fc : {&n.fc_gamma, &n.fc_beta}) {
      entries.push_back({fc->weight.name, &fc->weight.value, {channels, code}});
      entries.push_back({fc->bias.name, &fc->bias.value, {channels}});
    }
  };
  conv(conv1);
  conv(conv2);
  norm(norm1);
  norm(norm2);
  if (shortcut) conv(*shortcut);
}

}  // namespace meshinv::prior
