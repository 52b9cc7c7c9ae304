#include "core/nn/batch_norm.h"

#include <cmath>

namespace meshinv::nn {

BatchNorm::BatchNorm(const std::string& name, int channels, bool affine)
    : running_mean_name(name + ".running_mean"),
      running_var_name(name + ".running_var"),
      channels_(channels),
      affine_(affine) {
  running_mean.resize(channels, 1);
  running_mean.set_zero();
  running_var.resize(channels, 1);
  running_var.flat().setOnes();
  if (affine) {
    weight.name = name + ".weight";
    weight.resize({channels, 1, 1, 1});
    weight.value.flat().setOnes();
    bias.name = name + ".bias";
    bias.resize({channels, 1, 1, 1});
    bias.value.set_zero();
  }
}

std::vector<Parameter*> BatchNorm::parameters() {
  if (affine_) return {&weight, &bias};
  return {};
}

void BatchNorm::forward(const Tensor& x, Tensor& y) {
  check_shape(running_mean, {x.c(), 1, 1, 1}, running_mean_name + " (channels of the input)");
  forward_was_training_ = training;
  const int n = x.n(), c = x.c();
  const Eigen::Index plane = x.plane_size();
  const double count = double(n) * double(plane);
  Eigen::VectorXf mean(c);
  inverse_std_.resize(c);
  if (training) {
    // Two passes in double: plain float sums lose digits over 10⁶-element channels.
#pragma omp parallel for schedule(static)
    for (int ch = 0; ch < c; ++ch) {
      double sum = 0.0;
      for (int b = 0; b < n; ++b) {
        sum += Eigen::Map<const Eigen::VectorXf>(x.plane(b, ch), plane).cast<double>().sum();
      }
      const double m = sum / count;
      double squares = 0.0;
      for (int b = 0; b < n; ++b) {
        squares +=
            (Eigen::Map<const Eigen::VectorXf>(x.plane(b, ch), plane).cast<double>().array() - m)
                .square()
                .sum();
      }
      const double variance = squares / count;
      mean[ch] = float(m);
      inverse_std_[ch] = float(1.0 / std::sqrt(variance + double(kBatchNormEpsilon)));
      const double unbiased = count > 1 ? squares / (count - 1) : variance;
      running_mean.data()[ch] =
          (1 - kBatchNormMomentum) * running_mean.data()[ch] + kBatchNormMomentum * float(m);
      running_var.data()[ch] =
          (1 - kBatchNormMomentum) * running_var.data()[ch] + kBatchNormMomentum * float(unbiased);
    }
  } else {
    mean = running_mean.flat();
    inverse_std_ = (running_var.flat().array() + kBatchNormEpsilon).sqrt().inverse();
  }
  normalized_.resize(x.shape());
  y.resize(x.shape());
  const int planes = n * c;
#pragma omp parallel for schedule(static) if (x.size() > (1 << 16))
  for (int p = 0; p < planes; ++p) {
    const int ch = p % c;
    const auto in = Eigen::Map<const Eigen::ArrayXf>(x.data() + p * plane, plane);
    auto normalized = Eigen::Map<Eigen::ArrayXf>(normalized_.data() + p * plane, plane);
    normalized = (in - mean[ch]) * inverse_std_[ch];
    auto out = Eigen::Map<Eigen::ArrayXf>(y.data() + p * plane, plane);
    if (affine_) {
      out = normalized * weight.value.data()[ch] + bias.value.data()[ch];
    } else {
      out = normalized;
    }
  }
}

void BatchNorm::backward(const Tensor& dy, Tensor& dx, bool weight_gradients) {
  check_shape(dy, normalized_.shape(), running_mean_name + " output gradient");
  const int n = dy.n(), c = dy.c();
  const Eigen::Index plane = dy.plane_size();
  const double count = double(n) * double(plane);
  // Per channel: Σ dy and Σ dy·x̂ (for the batch-statistics term and the affine gradients).
  Eigen::VectorXd sum_dy = Eigen::VectorXd::Zero(c), sum_dy_xhat = Eigen::VectorXd::Zero(c);
#pragma omp parallel for schedule(static)
  for (int ch = 0; ch < c; ++ch) {
    for (int b = 0; b < n; ++b) {
      const auto g = Eigen::Map<const Eigen::ArrayXf>(dy.plane(b, ch), plane);
      const auto xhat = Eigen::Map<const Eigen::ArrayXf>(normalized_.plane(b, ch), plane);
      sum_dy[ch] += double(g.sum());
      sum_dy_xhat[ch] += double((g * xhat).sum());
    }
  }
  if (weight_gradients && affine_) {
    weight.gradient.flat() += sum_dy_xhat.cast<float>();
    bias.gradient.flat() += sum_dy.cast<float>();
  }
  dx.resize(dy.shape());
  const int planes = n * c;
#pragma omp parallel for schedule(static) if (dy.size() > (1 << 16))
  for (int p = 0; p < planes; ++p) {
    const int ch = p % c;
    const float gamma = affine_ ? weight.value.data()[ch] : 1.0f;
    const float scale = gamma * inverse_std_[ch];
    const auto g = Eigen::Map<const Eigen::ArrayXf>(dy.data() + p * plane, plane);
    auto out = Eigen::Map<Eigen::ArrayXf>(dx.data() + p * plane, plane);
    if (forward_was_training_) {
      const auto xhat = Eigen::Map<const Eigen::ArrayXf>(normalized_.data() + p * plane, plane);
      const float mean_dy = float(sum_dy[ch] / count);
      const float mean_dy_xhat = float(sum_dy_xhat[ch] / count);
      out = scale * (g - mean_dy - xhat * mean_dy_xhat);
    } else {
      out = scale * g;
    }
  }
}

}  // namespace meshinv::nn
