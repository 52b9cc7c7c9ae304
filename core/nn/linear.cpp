#include "core/nn/linear.h"

#include "geometry/error.h"

namespace meshinv::nn {

Linear::Linear(const std::string& name, int in_features, int out_features, bool with_bias)
    : in_(in_features), out_(out_features), with_bias_(with_bias) {
  weight.name = name + ".weight";
  weight.resize({out_, in_, 1, 1});
  weight.value.set_zero();
  if (with_bias_) {
    bias.name = name + ".bias";
    bias.resize({out_, 1, 1, 1});
    bias.value.set_zero();
  }
}

void Linear::forward(const Tensor& x, Tensor& y) {
  if (x.sample_size() != in_) {
    throw Error(weight.name + ": input has " + std::to_string(x.sample_size()) +
                " features per sample, the layer takes " + std::to_string(in_));
  }
  input_ = &x;
  y.resize(x.n(), out_);
  const Eigen::Map<const MatrixXfR> w(weight.value.data(), out_, in_);
  auto out = y.rows();
  out.noalias() = x.rows() * w.transpose();
  if (with_bias_) out.rowwise() += bias.value.flat().transpose();
}

void Linear::backward(const Tensor& dy, Tensor* dx, bool weight_gradients) {
  check_shape(dy, {input_->n(), out_, 1, 1}, weight.name + " output gradient");
  const Eigen::Map<const MatrixXfR> w(weight.value.data(), out_, in_);
  if (dx) {
    dx->resize(input_->shape());
    dx->rows().noalias() = dy.rows() * w;
  }
  if (weight_gradients) {
    Eigen::Map<MatrixXfR> dw(weight.gradient.data(), out_, in_);
    dw.noalias() += dy.rows().transpose() * input_->rows();
    if (with_bias_) bias.gradient.flat() += dy.rows().colwise().sum().transpose();
  }
}

std::vector<Parameter*> Linear::parameters() {
  if (with_bias_) return {&weight, &bias};
  return {&weight};
}

}  // namespace meshinv::nn
