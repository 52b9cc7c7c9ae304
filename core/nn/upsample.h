#pragma once
// Nearest-neighbour ×2 upsampling (F.interpolate(scale_factor=2, mode='nearest')): the
// generator's upsampling between blocks (method-reference §2.1).
#include "core/nn/tensor.h"

namespace meshinv::nn {

// x: N × C × H × W → y: N × C × 2H × 2W, y[.., 2i + a, 2j + b] = x[.., i, j].
void upsample_nearest2x(const Tensor& x, Tensor& y);
// Input gradient for the output gradient dy: the sum of each 2 × 2 block.
void upsample_nearest2x_backward(const Tensor& dy, Tensor& dx);

}  // namespace meshinv::nn
