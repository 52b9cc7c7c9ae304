#pragma once
// Stride-1 convolutions with few output channels (the generator's 64 → 3, 5×5 heads at up to
// 512 × 256), computed directly: for so few outputs im2col + GEMM is memory bound (the column
// matrix is 25× the input for 3 output rows), while the direct loop keeps the sums of a chunk of
// up to 64 columns of every output in registers across the whole reduction. Odd square kernels
// (3 or 5) with `pad = kernel / 2`, zero padding in y and any padding mode in x, as Conv2d's
// options say.
#include "core/nn/conv2d.h"

namespace meshinv::nn {

// Whether narrow_conv2d computes a layer of these options and output channel count.
bool narrow_conv2d_applies(const Conv2dOptions& options, int out_channels);

// x: N × C × H × W, weight: O × C × k × k, bias: O values or null → y: N × O × H × W (resized).
void narrow_conv2d(const Tensor& x, const Tensor& weight, const float* bias,
                   const Conv2dOptions& options, Tensor& y);

// The input gradient of narrow_conv2d: dy: N × O × H × W → dx: N × C × H × W (resized), the x
// padding's adjoint included (a replicated border column's gradient adds into the column it
// copies).
void narrow_conv2d_backward(const Tensor& dy, const Tensor& weight, const Conv2dOptions& options,
                            Tensor& dx);

}  // namespace meshinv::nn
