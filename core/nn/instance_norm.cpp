#include "core/nn/instance_norm.h"

#include <cmath>

#include "core/nn/batch_norm.h"

namespace meshinv::nn {

void InstanceNorm::forward(const Tensor& x, Tensor& y) {
  const Eigen::Index plane = x.plane_size();
  const int planes = x.n() * x.c();
  normalized_.resize(x.shape());
  y.resize(x.shape());
  inverse_std_.resize(planes);
#pragma omp parallel for schedule(static) if (x.size() > (1 << 16))
  for (int p = 0; p < planes; ++p) {
    const auto in = Eigen::Map<const Eigen::ArrayXf>(x.data() + p * plane, plane);
    const double mean = in.cast<double>().mean();
    const double variance = (in.cast<double>() - mean).square().mean();
    inverse_std_[p] = float(1.0 / std::sqrt(variance + double(kBatchNormEpsilon)));
    auto out = Eigen::Map<Eigen::ArrayXf>(normalized_.data() + p * plane, plane);
    out = (in - float(mean)) * inverse_std_[p];
    Eigen::Map<Eigen::ArrayXf>(y.data() + p * plane, plane) = out;
  }
}

void InstanceNorm::backward(const Tensor& dy, Tensor& dx) const {
  check_shape(dy, normalized_.shape(), "instance norm output gradient");
  const Eigen::Index plane = dy.plane_size();
  const int planes = dy.n() * dy.c();
  dx.resize(dy.shape());
#pragma omp parallel for schedule(static) if (dy.size() > (1 << 16))
  for (int p = 0; p < planes; ++p) {
    const auto g = Eigen::Map<const Eigen::ArrayXf>(dy.data() + p * plane, plane);
    const auto xhat = Eigen::Map<const Eigen::ArrayXf>(normalized_.data() + p * plane, plane);
    const float mean_g = g.mean();
    const float mean_g_xhat = (g * xhat).mean();
    Eigen::Map<Eigen::ArrayXf>(dx.data() + p * plane, plane) =
        inverse_std_[p] * (g - mean_g - xhat * mean_g_xhat);
  }
}

}  // namespace meshinv::nn
