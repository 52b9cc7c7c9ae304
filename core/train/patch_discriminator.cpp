#include "core/train/patch_discriminator.h"

#include <utility>

#include "core/nn/activations.h"

namespace meshinv::train {
namespace {

constexpr int kPatchKernel = 4;

nn::Conv2dOptions patch_conv(int stride) {
  nn::Conv2dOptions options;
  options.kernel_h = options.kernel_w = kPatchKernel;
  options.stride_h = options.stride_w = stride;
  options.pad_h = options.pad_w = 1;
  return options;
}

}  // namespace

PatchDiscriminator::PatchDiscriminator(const std::string& name, int input_channels,
                                       int base_channels, std::mt19937& rng) {
  const std::array<int, kPatchLayers> widths = {base_channels, 2 * base_channels, 4 * base_channels,
                                                8 * base_channels, 1};
  const std::array<int, kPatchLayers> strides = {2, 2, 2, 1, 1};
  int channels = input_channels;
  std::normal_distribution<float> normal(0.0f, kPatchInitStd);
  for (int i = 0; i < kPatchLayers; ++i) {
    convolutions_.push_back(std::make_unique<nn::Conv2d>(name + ".conv" + std::to_string(i),
                                                         channels, widths[size_t(i)],
                                                         patch_conv(strides[size_t(i)])));
    for (float& w : convolutions_.back()->weight.value.flat()) w = normal(rng);
    convolutions_.back()->bias.value.set_zero();
    channels = widths[size_t(i)];
  }
}

const nn::Tensor& PatchDiscriminator::forward(const nn::Tensor& x) {
  const nn::Tensor* current = &x;
  for (int i = 0; i + 1 < kPatchLayers; ++i) {
    convolutions_[size_t(i)]->forward(*current, conv_out_[size_t(i)]);
    if (i == 0) {
      active_[0] = conv_out_[0];
    } else {
      norms_[size_t(i - 1)].forward(conv_out_[size_t(i)], active_[size_t(i)]);
    }
    nn::leaky_relu(active_[size_t(i)], nn::kLeakyReluSlope, active_[size_t(i)]);
    current = &active_[size_t(i)];
  }
  convolutions_.back()->forward(*current, output_);
  return output_;
}

void PatchDiscriminator::backward(const nn::Tensor& output_gradient, nn::Tensor* x_gradient,
                                  bool weight_gradients) {
  nn::check_shape(output_gradient, output_.shape(), "PatchGAN output gradient");
  convolutions_.back()->backward(output_gradient, &gradient_a_, weight_gradients);
  for (int i = kPatchLayers - 2; i >= 0; --i) {
    nn::leaky_relu_backward(active_[size_t(i)], gradient_a_, nn::kLeakyReluSlope, gradient_a_);
    if (i > 0) {
      norms_[size_t(i - 1)].backward(gradient_a_, gradient_b_);
      std::swap(gradient_a_, gradient_b_);
    }
    nn::Tensor* dx = i > 0 ? &gradient_b_ : x_gradient;
    convolutions_[size_t(i)]->backward(gradient_a_, dx, weight_gradients);
    if (i > 0) std::swap(gradient_a_, gradient_b_);
  }
}

std::vector<nn::Parameter*> PatchDiscriminator::parameters() {
  std::vector<nn::Parameter*> result;
  for (auto& conv : convolutions_) {
    for (nn::Parameter* p : conv->parameters()) result.push_back(p);
  }
  return result;
}

std::vector<nn::StateEntry> PatchDiscriminator::state() {
  std::vector<nn::StateEntry> result;
  for (auto& conv : convolutions_) {
    const nn::Shape s = conv->weight.value.shape();
    result.push_back({conv->weight.name, &conv->weight.value, {s.n, s.c, s.h, s.w}});
    result.push_back({conv->bias.name, &conv->bias.value, {s.n}});
  }
  return result;
}

int64_t PatchDiscriminator::parameter_count() {
  int64_t count = 0;
  for (const nn::Parameter* p : parameters()) count += p->value.size();
  return count;
}

}  // namespace meshinv::train
