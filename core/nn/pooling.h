#pragma once
// Pooling over non-overlapping windows (stride = window, no padding): average pooling as
// F.avg_pool2d(x, k) (the discriminators' α masks, method-reference §2.2) and 2 × 2 max pooling
// (VGG-19); and, forward only, the overlapping windows of Inception-v3 (FID, method-reference §8):
// 3 × 3 max pooling with stride 2 and 3 × 3 average pooling with stride 1 and zero padding 1.
#include <vector>

#include "core/nn/tensor.h"

namespace meshinv::nn {

// x: N × C × H × W → y: N × C × ⌊H/k⌋ × ⌊W/k⌋, the mean of each k × k window (rows and
// columns beyond the last whole window are dropped, as PyTorch does).
void average_pool(const Tensor& x, int k, Tensor& y);
// Input gradient (shaped `input`) for the output gradient dy.
void average_pool_backward(const Tensor& dy, int k, const Shape& input, Tensor& dx);

class MaxPool2x2 {
 public:
  // x → y: N × C × ⌊H/2⌋ × ⌊W/2⌋; remembers which input each maximum came from (the first in
  // row-major order on ties, as PyTorch).
  void forward(const Tensor& x, Tensor& y);
  // dx is zero except at the remembered maxima, which get dy.
  void backward(const Tensor& dy, Tensor& dx) const;

 private:
  Shape input_;
  std::vector<int> argmax_;  // per output element: index inside its input plane
};

// How many windows a pooling counts along an axis: whole ones only (PyTorch's default), or also
// a last one that hangs over the end (ceil_mode=True; IS-Net's 2 × 2 pools, ONNX MaxPool
// ceil_mode = 1), which takes the maximum of the inputs it covers.
enum class PoolRounding { floor, ceil };

// Windows of `kernel` moved by `stride` along an axis of `size` ≥ kernel entries, counted with
// `rounding` (below). Throws meshinv::Error when none fits.
int pooled_windows(int size, int kernel, int stride, PoolRounding rounding);

// F.max_pool2d(x, kernel, stride, ceil_mode) without padding: y is N × C × Ho × Wo with
// Ho = ⌊(H − kernel)/stride⌋ + 1 (⌈…⌉ with `ceil`, PyTorch dropping a last window that would
// start outside x), each the maximum of its window. Needs H, W ≥ kernel.
void max_pool(const Tensor& x, int kernel, int stride, Tensor& y,
              PoolRounding rounding = PoolRounding::floor);
// F.avg_pool2d(x, kernel, stride, padding) with count_include_pad=True (PyTorch's default): the
// zero padding counts, so every window is divided by kernel². y is N × C ×
// ((H + 2·padding − kernel)/stride + 1) × (likewise for W).
void padded_average_pool(const Tensor& x, int kernel, int stride, int padding, Tensor& y);

}  // namespace meshinv::nn
