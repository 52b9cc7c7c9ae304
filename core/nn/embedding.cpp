#include "core/nn/embedding.h"

#include "geometry/error.h"

namespace meshinv::nn {

Embedding::Embedding(const std::string& name, int count, int dim) : count_(count), dim_(dim) {
  weight.name = name + ".weight";
  weight.resize({count_, dim_, 1, 1});
  weight.value.set_zero();
}

void Embedding::forward(const std::vector<int64_t>& indices, Tensor& y) {
  for (const int64_t index : indices) {
    if (index < 0 || index >= count_) {
      throw Error(weight.name + ": index " + std::to_string(index) + " is outside [0, " +
                  std::to_string(count_) + ")");
    }
  }
  indices_ = indices;
  y.resize(int(indices.size()), dim_);
  for (size_t b = 0; b < indices.size(); ++b) {
    y.rows().row(Eigen::Index(b)) = weight.value.rows().row(indices[b]);
  }
}

void Embedding::backward(const Tensor& dy) {
  check_shape(dy, {int(indices_.size()), dim_, 1, 1}, weight.name + " output gradient");
  auto dw = weight.gradient.rows();
  for (size_t b = 0; b < indices_.size(); ++b) {
    dw.row(indices_[b]) += dy.rows().row(Eigen::Index(b));
  }
}

}  // namespace meshinv::nn
