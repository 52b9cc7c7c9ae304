#pragma once
// A strided convolution whose kernel is a multiple of its stride, rewritten as a stride-1 one:
// with x' the padded input, output (i, j) reads x'[s_h·i + ky, s_w·j + kx]; writing
// ky = s_h·dy + py and kx = s_w·dx + px, it is a (kh/s_h) × (kw/s_w) stride-1 unpadded
// convolution of the space-to-depth map X[(c, py, px), a, b] = x'[s_h·a + py, s_w·b + px] (s_h·s_w
// times the channels, 1/(s_h·s_w) the positions) with the kernel rearranged the same way. The
// column matrix of the stride-1 form copies whole rows instead of gathering every s-th input,
// and its input gradient is the gather form instead of a scatter (core/nn/conv2d.h). The
// UV discriminators' and the PatchGAN's 4×4 stride-2 layers (method-reference §2.2, §2.3) run so.
#include "core/nn/conv2d.h"

namespace meshinv::nn {

// Whether a convolution of these options is strided with kernels divisible by the strides.
bool space_to_depth_applies(const Conv2dOptions& options);

// The stride-1 form's options: kernel (kh/s_h) × (kw/s_w), stride 1, no padding.
Conv2dOptions space_to_depth_options(const Conv2dOptions& options);

// x: N × C × H × W → X: N × (C·s_h·s_w) × Ha × Wa (resized), Ha × Wa the stride-1 form's input
// size for an output of `output_h` × `output_w`; the padding read through options' modes.
void space_to_depth(const Tensor& x, const Conv2dOptions& options, int output_h, int output_w,
                    Tensor& depth);

// The adjoint of space_to_depth: dX (as space_to_depth wrote X) → dx: N × C × H × W (resized to
// `input`), a replicated or wrapped border entry adding into the position it copies.
void space_to_depth_backward(const Tensor& depth_gradient, const Conv2dOptions& options,
                             const Shape& input, Tensor& input_gradient);

// weight: O × C × kh × kw → O × (C·s_h·s_w) × (kh/s_h) × (kw/s_w) (resized), and back (the
// rearrangement is a permutation, so its adjoint is its inverse).
void space_to_depth_weight(const Tensor& weight, const Conv2dOptions& options,
                           Tensor& depth_weight);
void depth_to_space_weight(const Tensor& depth_weight, const Conv2dOptions& options,
                           Tensor& weight);

}  // namespace meshinv::nn
