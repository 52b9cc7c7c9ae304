#include "core/prior/latent_sampling.h"

#include <random>

#include "geometry/error.h"

namespace meshinv::prior {

nn::Tensor sample_latent(int count, int dim, uint64_t seed, std::optional<float> truncation) {
  if (truncation && !(*truncation > 0.0f)) {
    throw Error("truncation must be positive, got " + std::to_string(*truncation));
  }
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> normal;
  nn::Tensor z(count, dim);
  for (Eigen::Index i = 0; i < z.size(); ++i) {
    float value = normal(rng);
    while (truncation && std::abs(value) > *truncation) value = normal(rng);
    z.data()[i] = value;
  }
  return z;
}

}  // namespace meshinv::prior
