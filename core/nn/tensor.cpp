#include "core/nn/tensor.h"

#include "geometry/error.h"

namespace meshinv::nn {

std::string Shape::to_string() const {
  return "(" + std::to_string(n) + ", " + std::to_string(c) + ", " + std::to_string(h) + ", " +
         std::to_string(w) + ")";
}

void check_shape(const Tensor& tensor, const Shape& expected, const std::string& what) {
  if (tensor.shape() != expected) {
    throw Error(what + ": expected shape " + expected.to_string() + ", got " +
                tensor.shape().to_string());
  }
}

}  // namespace meshinv::nn
