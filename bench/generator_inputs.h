#pragma once
// The inputs both generator benchmarks feed the official generator (generator_bench.cpp, its
// Google Benchmark timings, and generator_profile.cpp, its per-operation profile), so that their
// figures are of the same calls.
#include <cstdint>
#include <random>
#include <vector>

#include "core/nn/tensor.h"

namespace meshinv::bench {

// Standard-normal values from `seed` (latent codes, output gradients).
inline nn::Tensor random_tensor(nn::Shape shape, uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> normal;
  nn::Tensor t(shape);
  for (Eigen::Index i = 0; i < t.size(); ++i) t.data()[i] = normal(rng);
  return t;
}

// A class per sample, spread over the 200 classes of the official checkpoints.
inline std::vector<int64_t> classes(int batch) {
  std::vector<int64_t> result;
  for (int b = 0; b < batch; ++b) result.push_back((17 * b) % 200);
  return result;
}

}  // namespace meshinv::bench
