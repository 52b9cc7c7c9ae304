#include "core/nn/batch_norm.h"

#include <cmath>

#include "geometry/error.h"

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

void BatchNorm::sum_over_ranks(Eigen::VectorXd& sums) const {
  if (communicator) communicator->all_reduce_sum(sums.data(), size_t(sums.size()));
}

Eigen::VectorXd BatchNorm::channel_sums(const Tensor& x, const Eigen::VectorXd* shift) const {
  const int n = x.n(), c = x.c();
  const Eigen::Index plane = x.plane_size();
  Eigen::VectorXd sums = Eigen::VectorXd::Zero(c);
#pragma omp parallel for schedule(static)
  for (int ch = 0; ch < c; ++ch) {
    for (int b = 0; b < n; ++b) {
      const auto values = Eigen::Map<const Eigen::VectorXf>(x.plane(b, ch), plane).cast<double>();
      sums[ch] += shift ? (values.array() - (*shift)[ch]).square().sum() : values.sum();
    }
  }
  return sums;
}

void BatchNorm::forward(const Tensor& x, Tensor& y) {
  check_shape(running_mean, {x.c(), 1, 1, 1}, running_mean_name + " (channels of the input)");
  forward_was_training_ = training;
  const int n = x.n(), c = x.c();
  const Eigen::Index plane = x.plane_size();
  Eigen::VectorXf mean(c);
  inverse_std_.resize(c);
  if (training) {
    // Two passes in double (plain float sums lose digits over 10⁶-element channels); across
    // ranks the second pass is around the global mean, so the variance is the global batch's.
    // The value count rides with the first sums: one reduction per pass.
    Eigen::VectorXd sums(c + 1);
    sums << channel_sums(x, nullptr), double(n) * double(plane);
    sum_over_ranks(sums);
    count_ = sums[c];
    const Eigen::VectorXd means = sums.head(c) / count_;
    Eigen::VectorXd squares = channel_sums(x, &means);
    sum_over_ranks(squares);
    for (int ch = 0; ch < c; ++ch) {
      const double variance = squares[ch] / count_;
      mean[ch] = float(means[ch]);
      inverse_std_[ch] = float(1.0 / std::sqrt(variance + double(kBatchNormEpsilon)));
      const double unbiased = count_ > 1 ? squares[ch] / (count_ - 1) : variance;
      running_mean.data()[ch] =
          (1 - kBatchNormMomentum) * running_mean.data()[ch] + kBatchNormMomentum * mean[ch];
      running_var.data()[ch] =
          (1 - kBatchNormMomentum) * running_var.data()[ch] + kBatchNormMomentum * float(unbiased);
    }
  } else {
    mean = running_mean.flat();
    inverse_std_ = running_inverse_std();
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

Eigen::VectorXf BatchNorm::running_inverse_std() const {
  return (running_var.flat().array() + kBatchNormEpsilon).sqrt().inverse();
}

Tensor& BatchNorm::begin_fused_forward(const Shape& shape) {
  if (training || affine_) {
    throw Error(running_mean_name +
                ": only an inference-mode batch norm without affine part fuses into its producer");
  }
  check_shape(running_mean, {shape.c, 1, 1, 1}, running_mean_name + " (channels of the input)");
  forward_was_training_ = false;
  inverse_std_ = running_inverse_std();
  normalized_.resize(shape);
  return normalized_;
}

void BatchNorm::backward(const Tensor& dy, Tensor& dx, bool weight_gradients) {
  check_shape(dy, normalized_.shape(), running_mean_name + " output gradient");
  const int n = dy.n(), c = dy.c();
  const Eigen::Index plane = dy.plane_size();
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
  // This rank's share of the affine gradients (the trainer sums parameter gradients over the
  // ranks); the batch-statistics term needs the whole batch's sums.
  if (weight_gradients && affine_) {
    weight.gradient.flat() += sum_dy_xhat.cast<float>();
    bias.gradient.flat() += sum_dy.cast<float>();
  }
  if (forward_was_training_ && communicator) {
    Eigen::VectorXd sums(2 * c);
    sums << sum_dy, sum_dy_xhat;
    sum_over_ranks(sums);
    sum_dy = sums.head(c);
    sum_dy_xhat = sums.tail(c);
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
      const float mean_dy = float(sum_dy[ch] / count_);
      const float mean_dy_xhat = float(sum_dy_xhat[ch] / count_);
      out = scale * (g - mean_dy - xhat * mean_dy_xhat);
    } else {
      out = scale * g;
    }
  }
}

}  // namespace meshinv::nn
