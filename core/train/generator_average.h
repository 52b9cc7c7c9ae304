#pragma once
// The running average (EMA) of the generator that ConvMesh samples and saves (method-reference
// §7): after every generator step, every float tensor of the state (weights, W_orig and the
// spectral norms' u, v, batch-norm running statistics) moves as avg ← β·avg + (1 − β)·current,
// with β = α¹⁰⁰ in epochs 0–9, α¹⁰ in epochs 10–99 and α afterwards (α = 0.999).
#include <cstdint>
#include <vector>

#include "core/nn/state_dict.h"

namespace meshinv::train {

inline constexpr double kAverageDecay = 0.999;  // α, method-reference §7

// β for an update in `epoch` (0-based).
double average_decay(int64_t epoch, double alpha = kAverageDecay);

// avg ← β·avg + (1 − β)·current, entry by entry. Throws meshinv::Error when the two states do
// not list the same names and shapes.
void update_average(const std::vector<nn::StateEntry>& average,
                    const std::vector<nn::StateEntry>& current, double decay);
// avg ← current (the average starts as a copy of the generator).
void copy_state(const std::vector<nn::StateEntry>& destination,
                const std::vector<nn::StateEntry>& source);

}  // namespace meshinv::train
