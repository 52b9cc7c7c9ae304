#pragma once
// A layer's weight matrix packed as the left operand of the bf16 products (nn/bf16_products.h),
// packed again only when the weights change (bitwise): an inference run packs once, a training
// step's update repacks.
#include <cstdint>
#include <vector>

namespace meshinv::nn {

class Bf16PackedMatrix {
 public:
  // matrix(r, d) = matrix[r · stride + d], rows × depth. Call only where bf16 products are
  // available (nn/precision.h).
  void update(const float* matrix, int rows, int depth, int stride);
  const uint32_t* words() const { return words_.data(); }

 private:
  std::vector<float> source_;  // the matrix last packed, row after row
  int rows_ = 0, depth_ = 0;
  std::vector<uint32_t> words_;
};

}  // namespace meshinv::nn
