#include "core/nn/activations.h"

#include <cmath>

namespace meshinv::nn {
namespace {

// Runs f(i) over all elements, in parallel for large tensors.
template <class F>
void for_each_element(Eigen::Index size, F f) {
#pragma omp parallel for schedule(static) if (size > (1 << 16))
  for (Eigen::Index i = 0; i < size; ++i) f(i);
}

}  // namespace

void leaky_relu(const Tensor& x, float slope, Tensor& y) {
  if (&x != &y) y.resize(x.shape());
  const float* in = x.data();
  float* out = y.data();
  for_each_element(x.size(),
                   [=](Eigen::Index i) { out[i] = in[i] > 0.0f ? in[i] : slope * in[i]; });
}

void leaky_relu_backward(const Tensor& x, const Tensor& dy, float slope, Tensor& dx) {
  check_shape(dy, x.shape(), "LeakyReLU output gradient");
  if (&dx != &dy) dx.resize(x.shape());
  const float *in = x.data(), *g = dy.data();
  float* out = dx.data();
  for_each_element(x.size(), [=](Eigen::Index i) { out[i] = in[i] > 0.0f ? g[i] : slope * g[i]; });
}

void relu(const Tensor& x, Tensor& y) {
  if (&x != &y) y.resize(x.shape());
  const float* in = x.data();
  float* out = y.data();
  for_each_element(x.size(), [=](Eigen::Index i) { out[i] = in[i] > 0.0f ? in[i] : 0.0f; });
}

void relu_backward(const Tensor& x, const Tensor& dy, Tensor& dx) {
  check_shape(dy, x.shape(), "ReLU output gradient");
  if (&dx != &dy) dx.resize(x.shape());
  const float *in = x.data(), *g = dy.data();
  float* out = dx.data();
  for_each_element(x.size(), [=](Eigen::Index i) { out[i] = in[i] > 0.0f ? g[i] : 0.0f; });
}

void tanh(const Tensor& x, Tensor& y) {
  if (&x != &y) y.resize(x.shape());
  const float* in = x.data();
  float* out = y.data();
  for_each_element(x.size(), [=](Eigen::Index i) { out[i] = std::tanh(in[i]); });
}

void tanh_backward(const Tensor& y, const Tensor& dy, Tensor& dx) {
  check_shape(dy, y.shape(), "tanh output gradient");
  if (&dx != &dy) dx.resize(y.shape());
  const float *out = y.data(), *g = dy.data();
  float* result = dx.data();
  for_each_element(y.size(), [=](Eigen::Index i) { result[i] = g[i] * (1.0f - out[i] * out[i]); });
}

void sigmoid(const Tensor& x, Tensor& y) {
  if (&x != &y) y.resize(x.shape());
  const float* in = x.data();
  float* out = y.data();
  for_each_element(x.size(), [=](Eigen::Index i) { out[i] = 1.0f / (1.0f + std::exp(-in[i])); });
}

void sigmoid_backward(const Tensor& y, const Tensor& dy, Tensor& dx) {
  check_shape(dy, y.shape(), "sigmoid output gradient");
  if (&dx != &dy) dx.resize(y.shape());
  const float *out = y.data(), *g = dy.data();
  float* result = dx.data();
  for_each_element(y.size(), [=](Eigen::Index i) { result[i] = g[i] * out[i] * (1.0f - out[i]); });
}

}  // namespace meshinv::nn
