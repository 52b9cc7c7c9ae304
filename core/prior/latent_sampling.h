#pragma once
// Latent codes for sampling the generator: z ~ N(0, I), optionally truncated by rejection
// (method-reference §7: every component with |z_i| > σ is redrawn until it lies within σ;
// ConvMesh evaluates CUB class-conditional models with σ = 0.25).
#include <cstdint>
#include <optional>

#include "core/nn/tensor.h"

namespace meshinv::prior {

inline constexpr float kCubClassTruncation = 0.25f;  // method-reference §7

// count × dim × 1 × 1 codes from a seeded generator (the same seed gives the same codes).
// Throws meshinv::Error for a truncation that is not positive.
nn::Tensor sample_latent(int count, int dim, uint64_t seed, std::optional<float> truncation);

}  // namespace meshinv::prior
