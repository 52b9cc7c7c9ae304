#pragma once
// Bilinear resizing to any size with half-pixel centres: ONNX Resize (mode linear,
// coordinate_transformation_mode half_pixel), which is F.interpolate(mode='bilinear',
// align_corners=False) without antialiasing. IS-Net upsamples its decoder maps and the final
// side output with it. Forward only (inference).
#include <vector>

#include "core/nn/tensor.h"

namespace meshinv::nn {

// Along one axis of `input_size` samples resized to `output_size`: output o reads input `first[o]`
// with weight 1 − weight[o] and `second[o]` with weight[o], at the half-pixel position
// (o + ½)·input/output − ½ clamped to [0, input − 1]. For resizing other layouts (an interleaved
// photo, a mask) with the same definition.
struct BilinearTaps {
  std::vector<int> first, second;
  std::vector<float> weight;
};
BilinearTaps bilinear_taps(int input_size, int output_size);

// x: N × C × H × W → y: N × C × out_h × out_w. Output pixel (i, j) samples x at
// ((i + ½)·H/out_h − ½, (j + ½)·W/out_w − ½), the coordinates clamped to [0, H − 1] × [0, W − 1]
// (so the border replicates). Throws meshinv::Error for an empty input or output size.
void resize_bilinear(const Tensor& x, int out_h, int out_w, Tensor& y);

}  // namespace meshinv::nn
