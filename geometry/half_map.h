#pragma once
// The generator's half-width maps and the full maps they expand to (method-reference §1.7).
#include "geometry/planar_map.h"

namespace meshinv {

// Full map (C×H×2N) from a half map (C×H×N, N even) covering u ∈ [0.25, 0.75]:
// full = [flip(half)[:, N/2:], half, flip(half)[:, :N/2]] along the width.
PlanarMap symmetrize_half_map(const PlanarMap& half);

// Gradient w.r.t. the half map of symmetrize_half_map, for the full-map gradient.
PlanarMap symmetrize_half_map_adjoint(const PlanarMap& full_gradient);

// The half map (C×H×N) a full map of symmetrize_half_map (C×H×2N, 2N a multiple of 4) came
// from: its columns N/2 … 3N/2 − 1. Throws meshinv::Error for a width that is not a multiple of 4.
PlanarMap half_of_symmetric_map(const PlanarMap& full);

// The same two on caller-owned planes (the generator's per-iteration buffers): half is
// channels × height × n, full channels × height × 2n, n even (and, for the adjoint, a multiple
// of 2 so that every half column has its two full columns).
void symmetrize_half_map(const float* half, int channels, int height, int n, float* full);
void symmetrize_half_map_adjoint(const float* full_gradient, int channels, int height, int n,
                                 float* half_gradient);

// Replaces the first and last rows of every channel by their mean over the columns, so that each
// pole gets one displacement (applied to half mesh maps before symmetrising). In place.
void adjust_poles(PlanarMap& map);

// Adjoint of adjust_poles (also in place): each pole-row gradient becomes its row mean.
void adjust_poles_adjoint(PlanarMap& gradient);

}  // namespace meshinv
