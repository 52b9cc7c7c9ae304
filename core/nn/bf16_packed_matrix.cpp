#include "core/nn/bf16_packed_matrix.h"

#include <algorithm>
#include <cstring>

#include "core/nn/bf16_products.h"

namespace meshinv::nn {

void Bf16PackedMatrix::update(const float* matrix, int rows, int depth, int stride) {
  bool same = rows == rows_ && depth == depth_;
  for (int r = 0; r < rows && same; ++r) {
    same = std::memcmp(matrix + size_t(r) * stride, source_.data() + size_t(r) * depth,
                       sizeof(float) * size_t(depth)) == 0;
  }
  if (same) return;
  rows_ = rows;
  depth_ = depth;
  source_.resize(size_t(rows) * depth);
  for (int r = 0; r < rows; ++r) {
    std::copy(matrix + size_t(r) * stride, matrix + size_t(r) * stride + depth,
              source_.begin() + ptrdiff_t(r) * depth);
  }
  words_.resize(bf16::packed_left_words(rows, depth));
  bf16::pack_left(source_.data(), rows, depth, depth, words_.data());
}

}  // namespace meshinv::nn
