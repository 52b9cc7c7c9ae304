#include "core/nn/spectral_norm.h"

#include <algorithm>
#include <cmath>

#include "geometry/error.h"

namespace meshinv::nn {

SpectralNorm::SpectralNorm(const std::string& name, const Shape& weight_shape)
    : u_name(name + ".weight_u"), v_name(name + ".weight_v") {
  weight_orig.name = name + ".weight_orig";
  weight_orig.resize(weight_shape);
  weight_orig.value.set_zero();
  u.resize(weight_shape.n, 1);
  u.set_zero();
  v.resize(int(weight_shape.count() / weight_shape.n), 1);
  v.set_zero();
}

void SpectralNorm::normalize(Tensor& weight, bool training) {
  const Tensor& original = weight_orig.value;
  const Eigen::Map<const MatrixXfR> w(original.data(), original.n(), original.sample_size());
  if (training) {
    Eigen::VectorXf next_v = w.transpose() * u.flat();
    v.flat() = next_v / std::max(next_v.norm(), kSpectralNormEpsilon);
    Eigen::VectorXf next_u = w * v.flat();
    u.flat() = next_u / std::max(next_u.norm(), kSpectralNormEpsilon);
  }
  sigma_ = u.flat().dot(w * v.flat());
  if (!(sigma_ != 0.0f) || !std::isfinite(sigma_)) {
    throw Error(weight_orig.name + ": spectral norm σ = uᵀ·W·v is " + std::to_string(sigma_));
  }
  weight.resize(original.shape());
  weight.flat() = original.flat() / sigma_;
}

void SpectralNorm::backward(const Tensor& weight_gradient) {
  check_shape(weight_gradient, weight_orig.value.shape(), weight_orig.name + " gradient");
  const Tensor& original = weight_orig.value;
  const float inner = weight_gradient.flat().dot(original.flat());
  Eigen::Map<MatrixXfR> g(weight_orig.gradient.data(), original.n(), original.sample_size());
  g += Eigen::Map<const MatrixXfR>(weight_gradient.data(), original.n(), original.sample_size()) /
       sigma_;
  g.noalias() -= (inner / (sigma_ * sigma_)) * u.flat() * v.flat().transpose();
}

}  // namespace meshinv::nn
