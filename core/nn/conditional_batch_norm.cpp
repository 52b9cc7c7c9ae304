#include "core/nn/conditional_batch_norm.h"

#include "core/nn/activations.h"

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

WinogradEpilogue ConditionalBatchNorm::leaky_relu_epilogue(const Tensor& code, const Shape& shape,
                                                           float slope, const Tensor* residual) {
  fc_gamma.forward(code, gamma_);
  fc_beta.forward(code, beta_);
  check_shape(gamma_, {shape.n, shape.c, 1, 1}, norm.running_mean_name + " (input of the CBN)");
  scale_.resize(gamma_.shape());
  scale_.flat() = gamma_.flat().array() + 1.0f;
  WinogradEpilogue epilogue;
  epilogue.normalized = &norm.begin_fused_forward(shape);
  epilogue.mean = norm.running_mean.data();
  epilogue.inverse_std = norm.inverse_std().data();
  epilogue.scale = scale_.data();
  epilogue.shift = beta_.data();
  epilogue.slope = slope;
  epilogue.residual = residual;
  return epilogue;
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
  code_backward(code_gradient, weight_gradients);
}

void ConditionalBatchNorm::leaky_relu_backward(const Tensor& activated, const Tensor& dy,
                                               float slope, Tensor& dx, Tensor& code_gradient,
                                               bool weight_gradients) {
  if (norm.forward_was_training()) {
    nn::leaky_relu_backward(activated, dy, slope, activation_gradient_);
    backward(activation_gradient_, dx, code_gradient, weight_gradients);
    return;
  }
  // Running statistics: x̂ = (x − μ)/σ with constants, so dx = g·(1 + γ)/σ per channel, where g
  // is dy through the LeakyReLU.
  const Tensor& xhat = norm.normalized();
  check_shape(dy, xhat.shape(), norm.running_mean_name + " output gradient");
  const int c = dy.c();
  const Eigen::Index plane = dy.plane_size();
  const int planes = dy.n() * c;
  gamma_gradient_.resize(gamma_.shape());
  beta_gradient_.resize(beta_.shape());
  dx.resize(dy.shape());
  const Eigen::VectorXf& inverse_std = norm.inverse_std();
#pragma omp parallel for schedule(static) if (dy.size() > (1 << 16))
  for (int p = 0; p < planes; ++p) {
    const auto upstream = Eigen::Map<const Eigen::ArrayXf>(dy.data() + p * plane, plane);
    const auto normalized = Eigen::Map<const Eigen::ArrayXf>(xhat.data() + p * plane, plane);
    auto out = Eigen::Map<Eigen::ArrayXf>(dx.data() + p * plane, plane);
    // g first (the activation's input as forward computed it), then the sums and the scale
    // while the plane is still in cache.
    const auto activation_input = normalized * (1.0f + gamma_.data()[p]) + beta_.data()[p];
    out = (activation_input > 0.0f).select(upstream, slope * upstream);
    gamma_gradient_.data()[p] = (out * normalized).sum();
    beta_gradient_.data()[p] = out.sum();
    out *= (1.0f + gamma_.data()[p]) * inverse_std[p % c];
  }
  code_backward(code_gradient, weight_gradients);
}

void ConditionalBatchNorm::code_backward(Tensor& code_gradient, bool weight_gradients) {
  fc_gamma.backward(gamma_gradient_, &code_gradient_, weight_gradients);
  code_gradient.flat() += code_gradient_.flat();
  fc_beta.backward(beta_gradient_, &code_gradient_, weight_gradients);
  code_gradient.flat() += code_gradient_.flat();
}

}  // namespace meshinv::nn
