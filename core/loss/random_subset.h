#pragma once
// The Chamfer texture loss's random subsampling (distChamfer_downsample, method-reference §5): at
// most `max_count` distinct indices of 0..count−1, drawn afresh on every call. Seeded and exactly
// reproducible across compilers: std::mt19937_64 is fully specified by the standard and the
// bounded draw is ours (the standard distributions are implementation-defined).
#include <cstdint>
#include <random>
#include <vector>

namespace meshinv::loss {

class RandomSubset {
 public:
  explicit RandomSubset(std::uint64_t seed) : engine_(seed) {}

  // All of 0..count−1 in order when count ≤ max_count (no draw: the reference's permutation then
  // keeps every point and order does not matter to a Chamfer term); otherwise the first
  // max_count entries of a partial Fisher–Yates shuffle.
  const std::vector<int>& draw(int count, int max_count);

 private:
  std::uint64_t below(std::uint64_t bound);  // uniform in [0, bound), bound > 0

  std::mt19937_64 engine_;
  std::vector<int> indices_;
};

}  // namespace meshinv::loss
