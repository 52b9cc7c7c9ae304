#include "core/train/uv_discriminator.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

#include "core/nn/activations.h"
#include "geometry/error.h"

namespace meshinv::train {
namespace {

nn::Conv2dOptions uv_conv(int kernel, int stride) {
  nn::Conv2dOptions options;
  options.kernel_h = options.kernel_w = kernel;
  options.stride_h = options.stride_w = stride;
  options.pad_h = options.pad_w = kernel == 4 ? 1 : kernel / 2;
  options.mode_h = nn::PaddingMode::zeros;
  options.mode_w = nn::PaddingMode::circular;  // `circpad` in x (method-reference §2.2)
  return options;
}

void initialize_default(nn::Conv2d& conv, std::mt19937& rng) {
  const float bound = 1.0f / std::sqrt(float(conv.weight.value.sample_size()));
  std::uniform_real_distribution<float> uniform(-bound, bound);
  for (float& w : conv.weight.value.flat()) w = uniform(rng);
  for (float& b : conv.bias.value.flat()) b = uniform(rng);
}

}  // namespace

nn::Tensor positional_channels(int height, int width) {
  const double pi = 3.14159265358979323846;
  nn::Tensor channels(1, kPositionalChannels, height, width);
  for (int r = 0; r < height; ++r) {
    for (int c = 0; c < width; ++c) {
      const double row = pi * r / height, column = -pi + 2 * pi * c / width;
      channels.at(0, 0, r, c) = float(std::cos(row));
      channels.at(0, 1, r, c) = float(std::sin(row));
      channels.at(0, 2, r, c) = float(std::cos(column));
      channels.at(0, 3, r, c) = float(std::sin(column));
    }
  }
  return channels;
}

UvDiscriminator::UvDiscriminator(const std::string& name, int input_channels,
                                 const std::vector<UvLayer>& layers, int class_count,
                                 std::mt19937& rng)
    : name_(name), input_channels_(input_channels) {
  if (layers.empty()) throw Error(name + ": a UV discriminator needs at least one hidden layer");
  int channels = input_channels + kPositionalChannels;
  for (size_t i = 0; i < layers.size(); ++i) {
    convolutions_.push_back(std::make_unique<nn::Conv2d>(
        name + ".conv" + std::to_string(i), channels, layers[i].out_channels,
        uv_conv(layers[i].kernel, layers[i].stride)));
    channels = layers[i].out_channels;
  }
  convolutions_.push_back(
      std::make_unique<nn::Conv2d>(name + ".output", channels, 1, uv_conv(kOutputKernel, 1)));
  for (auto& conv : convolutions_) initialize_default(*conv, rng);
  const nn::Conv2dOptions first = convolutions_[0]->options();
  map_conv_ = std::make_unique<nn::Conv2d>(name + ".conv0 (maps)", input_channels,
                                           layers[0].out_channels, first);
  nn::Conv2dOptions positional = first;
  positional.bias = false;
  positional_conv_ = std::make_unique<nn::Conv2d>(name + ".conv0 (positional)", kPositionalChannels,
                                                  layers[0].out_channels, positional);
  norms_.reserve(convolutions_.size());
  for (auto& conv : convolutions_) norms_.emplace_back(*conv, rng);
  if (class_count > 0) {
    embedding_.emplace(name + ".embedding", class_count, channels);
    std::normal_distribution<float> normal;  // nn.Embedding's N(0, 1)
    for (float& w : embedding_->weight.value.flat()) w = normal(rng);
  }
  activations_.resize(layers.size());
}

const nn::Tensor& UvDiscriminator::forward(const nn::Tensor& x, const std::vector<int64_t>& classes,
                                           bool training) {
  if (x.c() != input_channels_) {
    throw Error(name_ + ": expected " + std::to_string(input_channels_) + " input channels, got " +
                x.shape().to_string());
  }
  const int n = x.n();
  if (positional_.h() != x.h() || positional_.w() != x.w())
    positional_ = positional_channels(x.h(), x.w());
  for (SpectralNormBinding& norm : norms_) norm.prepare(training);
  split_first_layer();
  map_conv_->forward(x, activations_[0]);
  positional_conv_->forward(positional_, positional_output_);
  for (int b = 0; b < n; ++b) {
    Eigen::Map<Eigen::VectorXf>(activations_[0].sample(b), positional_output_.size()) +=
        positional_output_.flat();
  }
  const nn::Tensor* current = &activations_[0];
  for (size_t i = 0; i + 1 < convolutions_.size(); ++i) {
    if (i > 0) convolutions_[i]->forward(*current, activations_[i]);
    // In place: a positive slope keeps the sign, so backward can read the output.
    nn::leaky_relu(activations_[i], nn::kLeakyReluSlope, activations_[i]);
    current = &activations_[i];
  }
  convolutions_.back()->forward(*current, output_);
  if (embedding_) {
    if (classes.size() != size_t(n)) {
      throw Error(name_ + ": " + std::to_string(classes.size()) + " classes for " +
                  std::to_string(n) + " inputs");
    }
    classes_ = classes;
    embedding_->forward(classes, class_rows_);
    const nn::Tensor& feature = *current;
    for (int b = 0; b < n; ++b) {
      Eigen::Map<Eigen::VectorXf> out(output_.sample(b), output_.plane_size());
      const Eigen::Map<const nn::MatrixXfR> f(feature.sample(b), feature.c(), feature.plane_size());
      out += f.transpose() * Eigen::Map<const Eigen::VectorXf>(class_rows_.sample(b), f.rows());
    }
  }
  return output_;
}

void UvDiscriminator::backward(const nn::Tensor& output_gradient, nn::Tensor* x_gradient,
                               bool weight_gradients) {
  nn::check_shape(output_gradient, output_.shape(), name_ + " output gradient");
  const int n = output_.n();
  convolutions_.back()->backward(output_gradient, &gradient_a_, weight_gradients);
  if (embedding_) {
    const nn::Tensor& feature = activations_.back();
    feature_gradient_.resize(n, feature.c());
    for (int b = 0; b < n; ++b) {
      const Eigen::Map<const Eigen::VectorXf> dy(output_gradient.sample(b),
                                                 output_gradient.plane_size());
      const Eigen::Map<const nn::MatrixXfR> f(feature.sample(b), feature.c(), feature.plane_size());
      Eigen::Map<nn::MatrixXfR> df(gradient_a_.sample(b), feature.c(), feature.plane_size());
      const Eigen::Map<const Eigen::VectorXf> e(class_rows_.sample(b), feature.c());
      df += e * dy.transpose();
      Eigen::Map<Eigen::VectorXf>(feature_gradient_.sample(b), feature.c()) = f * dy;
    }
    if (weight_gradients) embedding_->backward(feature_gradient_);
  }
  for (size_t i = convolutions_.size() - 1; i-- > 1;) {
    nn::leaky_relu_backward(activations_[i], gradient_a_, nn::kLeakyReluSlope, gradient_a_);
    convolutions_[i]->backward(gradient_a_, &gradient_b_, weight_gradients);
    std::swap(gradient_a_, gradient_b_);
  }
  nn::leaky_relu_backward(activations_[0], gradient_a_, nn::kLeakyReluSlope, gradient_a_);
  if (weight_gradients) {
    map_conv_->weight.gradient.set_zero();
    map_conv_->bias.gradient.set_zero();
    positional_conv_->weight.gradient.set_zero();
  }
  map_conv_->backward(gradient_a_, x_gradient, weight_gradients);
  if (weight_gradients) {
    positional_gradient_.resize(positional_output_.shape());
    positional_gradient_.set_zero();
    for (int b = 0; b < n; ++b) {
      positional_gradient_.flat() +=
          Eigen::Map<const Eigen::VectorXf>(gradient_a_.sample(b), positional_gradient_.size());
    }
    positional_conv_->backward(positional_gradient_, nullptr, true);
    join_first_layer_gradients();
    for (SpectralNormBinding& norm : norms_) norm.collect_gradient();
  }
}

void UvDiscriminator::split_first_layer() {
  const nn::Tensor& weight = convolutions_[0]->weight.value;
  const Eigen::Index taps = weight.plane_size();
  for (int o = 0; o < weight.n(); ++o) {
    const float* row = weight.sample(o);
    std::copy(row, row + input_channels_ * taps, map_conv_->weight.value.sample(o));
    std::copy(row + input_channels_ * taps, row + weight.sample_size(),
              positional_conv_->weight.value.sample(o));
  }
  map_conv_->bias.value = convolutions_[0]->bias.value;
}

void UvDiscriminator::join_first_layer_gradients() {
  nn::Tensor& gradient = convolutions_[0]->weight.gradient;
  const Eigen::Index taps = gradient.plane_size();
  for (int o = 0; o < gradient.n(); ++o) {
    Eigen::Map<Eigen::VectorXf>(gradient.sample(o), input_channels_ * taps) +=
        Eigen::Map<const Eigen::VectorXf>(map_conv_->weight.gradient.sample(o),
                                          input_channels_ * taps);
    Eigen::Map<Eigen::VectorXf>(gradient.sample(o) + input_channels_ * taps,
                                kPositionalChannels * taps) +=
        Eigen::Map<const Eigen::VectorXf>(positional_conv_->weight.gradient.sample(o),
                                          kPositionalChannels * taps);
  }
  convolutions_[0]->bias.gradient.flat() += map_conv_->bias.gradient.flat();
}

std::vector<nn::Parameter*> UvDiscriminator::parameters() {
  std::vector<nn::Parameter*> result;
  for (size_t i = 0; i < convolutions_.size(); ++i) {
    result.push_back(&norms_[i].weight_orig());
    result.push_back(&convolutions_[i]->bias);
  }
  if (embedding_) result.push_back(&embedding_->weight);
  return result;
}

std::vector<nn::StateEntry> UvDiscriminator::state() {
  std::vector<nn::StateEntry> result;
  for (size_t i = 0; i < convolutions_.size(); ++i) {
    norms_[i].append_state(result);
    nn::Parameter& bias = convolutions_[i]->bias;
    result.push_back({bias.name, &bias.value, {bias.value.size()}});
  }
  if (embedding_) {
    result.push_back({embedding_->weight.name,
                      &embedding_->weight.value,
                      {embedding_->count(), embedding_->dim()}});
  }
  return result;
}

int64_t UvDiscriminator::parameter_count() {
  int64_t count = 0;
  for (const nn::Parameter* p : parameters()) count += p->value.size();
  return count;
}

}  // namespace meshinv::train
