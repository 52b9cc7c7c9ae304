#pragma once
// A latent code read from the user's .npy file (meshinv generate --z): the file must hold one
// code of the model's latent size, and every component must be a plausible draw of N(0, I).
#include <string>

#include "core/nn/tensor.h"

namespace meshinv::prior {

// Codes are drawn from N(0, I): a component a thousand σ out is no code of the prior, and far
// beyond it the network's activations overflow (z = 1e30 gave an all-NaN mesh).
inline constexpr float kMaxLatentMagnitude = 1e3f;

// The 1 × dim code in `path` (float32, shape (dim,) or (1, dim)). Throws meshinv::Error naming
// `path` for another shape, a non-finite component or one outside ±kMaxLatentMagnitude.
nn::Tensor read_latent_file(const std::string& path, int dim);

}  // namespace meshinv::prior
