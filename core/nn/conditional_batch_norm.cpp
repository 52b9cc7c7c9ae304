#include "core/nn/conditional_batch_norm.h"

namespace meshinv::nn {

ConditionalBatchNorm::ConditionalBatchNorm(const std::string& name, int channels, int code_size)
    : norm(name + ".norm", channels, false),
      fc_gamma(name + ".fc_gamma", code_size, channels),
      fc_beta(name + ".fc_beta", code_size, channels) {}

std::vector<Parameter*> ConditionalBatchNorm::parameters() {
  std::vector<Parameter*> result = fc_gamma.parameters();
  for (Parameter* p : fc_beta.parameters()) result.push_back(p);
  return result;
}

void ConditionalBatchNorm::forward(const Tensor& x, const Tensor& code, Tensor& y) {
  fc_gamma.forward(code, gamma_);
  fc_beta.forward(code, beta_);
  // y is the normalised input first; then scaled and shifted in place.
  norm.forward(x, y);
  const int c = x.c();
  const Eigen::Index plane = x.plane_size();
  const int planes = x.n() * c;
#pragma omp parallel for schedule(static) if (x.size() > (1 << 16))
  for (int p = 0; p < planes; ++p) {
    auto out = Eigen::Map<Eigen::ArrayXf>(y.data() + p * plane, plane);
    out = out * (1.0f + gamma_.data()[p]) + beta_.data()[p];
  }
}

void ConditionalBatchNorm::backward(const Tensor& dy, Tensor& dx, Tensor& code_gradient,
                                    bool weight_gradients) {
  const Tensor& xhat = norm.normalized();
  check_shape(dy, xhat.shape(), norm.running_mean_name + " output gradient");
  const int c = dy.c();
  const Eigen::Index plane = dy.plane_size();
  const int planes = dy.n() * c;
  gamma_gradient_.resize(gamma_.shape());
  beta_gradient_.resize(beta_.shape());
  normalized_gradient_.resize(dy.shape());
#pragma omp parallel for schedule(static) if (dy.size() > (1 << 16))
  for (int p = 0; p < planes; ++p) {
    const auto g = Eigen::Map<const Eigen::ArrayXf>(dy.data() + p * plane, plane);
    const auto normalized = Eigen::Map<const Eigen::ArrayXf>(xhat.data() + p * plane, plane);
    gamma_gradient_.data()[p] = (g * normalized).sum();
    beta_gradient_.data()[p] = g.sum();
    Eigen::Map<Eigen::ArrayXf>(normalized_gradient_.data() + p * plane, plane) =
        g * (1.0f + gamma_.data()[p]);
  }
  norm.backward(normalized_gradient_, dx, weight_gradients);
  fc_gamma.backward(gamma_gradient_, &code_gradient_, weight_gradients);
  code_gradient.flat() += code_gradient_.flat();
  fc_beta.backward(beta_gradient_, &code_gradient_, weight_gradients);
  code_gradient.flat() += code_gradient_.flat();
}

}  // namespace meshinv::nn
