#include "core/loss/random_subset.h"

#include <numeric>
#include <utility>

namespace meshinv::loss {

std::uint64_t RandomSubset::below(std::uint64_t bound) {
  // Lemire's multiply-shift with rejection: unbiased, one draw in the common case.
  unsigned __int128 product = (unsigned __int128)engine_() * bound;
  std::uint64_t low = std::uint64_t(product);
  if (low < bound) {
    const std::uint64_t threshold = (0 - bound) % bound;
    while (low < threshold) {
      product = (unsigned __int128)engine_() * bound;
      low = std::uint64_t(product);
    }
  }
  return std::uint64_t(product >> 64);
}

const std::vector<int>& RandomSubset::draw(int count, int max_count) {
  indices_.resize(size_t(count > 0 ? count : 0));
  std::iota(indices_.begin(), indices_.end(), 0);
  if (count <= max_count) return indices_;
  for (int i = 0; i < max_count; ++i) {
    const int j = i + int(below(std::uint64_t(count - i)));
    std::swap(indices_[size_t(i)], indices_[size_t(j)]);
  }
  indices_.resize(size_t(max_count));
  return indices_;
}

}  // namespace meshinv::loss
