#pragma once
// 2D convolution (PyTorch's nn.Conv2d cross-correlation, same weight layout) with any kernel,
// stride and padding, the padding mode chosen per axis, so that the reference's
// `F.pad(replicate in x)` + `Conv2d(padding=(p, 0))` is one layer here.
//
// Computed as im2col + Eigen GEMM over bands of output rows (a band's column matrix stays around
// a megabyte), the bands of all samples in parallel (OpenMP). The input gradient of a stride-1
// convolution is the same kind of product in gather form, over bands of input rows: each input
// position collects the output-gradient taps that read it (the padding's adjoint folded into the
// gather), so bands write disjoint rows and no thread needs a private copy of the gradient.
// Strided convolutions, whose gather would mostly multiply zeros, scatter the column gradient
// instead. Stride-1 3×3 convolutions with zero padding in y, large enough to pay, run forward
// and input gradient as F(4×4, 3×3) Winograd correlations instead (core/nn/winograd3x3.h; the
// weight gradient of training keeps the im2col product); layers with at most 4 output channels
// (the 5×5 heads) run directly (core/nn/narrow_conv2d.h), and so does the input gradient of those
// with at most 4 input channels (zero or circular x padding); strided convolutions whose kernel is
// a multiple of the stride (the discriminators' 4×4 stride-2 layers) run as the equivalent stride-1
// convolution of the space-to-depth input (core/nn/space_to_depth.h). The object keeps its
// per-thread buffers, and the Winograd-transformed kernels until the weights change, between calls.
#include <memory>
#include <utility>
#include <vector>

#include "core/nn/bf16_packed_matrix.h"
#include "core/nn/padding.h"
#include "core/nn/tensor.h"
#include "core/nn/winograd3x3.h"

namespace meshinv::nn {

struct Conv2dOptions {
  int kernel_h = 3, kernel_w = 3;
  int stride_h = 1, stride_w = 1;
  int pad_h = 0, pad_w = 0;  // rows / columns read beyond each side
  PaddingMode mode_h = PaddingMode::zeros, mode_w = PaddingMode::zeros;
  bool bias = true;
  // Spacing of the kernel taps (PyTorch's dilation): IS-Net's 3×3 layers with 2, 4 and 8. Dilated
  // layers run on the im2col product, forward and backward (input gradient in scatter form).
  int dilation_h = 1, dilation_w = 1;
};

class Conv2d {
 public:
  // weight: out × in × kernel_h × kernel_w, bias: out; both start at zero.
  Conv2d(const std::string& name, int in_channels, int out_channels, const Conv2dOptions& options);

  // x: N × in × H × W → y: N × out × Ho × Wo with
  // Ho = (H + 2·pad_h − dilation_h·(kernel_h − 1) − 1)/stride_h + 1 (likewise Wo). Caches &x for
  // backward: x must stay alive and unchanged until then. With an epilogue (only where
  // fuses_epilogue(x.shape())), y holds the epilogue's output instead of the convolution's.
  void forward(const Tensor& x, Tensor& y, const WinogradEpilogue* epilogue = nullptr);
  // Whether forward can apply an epilogue for this input: Winograd layers without a bias.
  bool fuses_epilogue(const Shape& input) const;
  // For dy (N × out × Ho × Wo): writes the input gradient into *dx (skipped when null) and, when
  // `weight_gradients`, adds dL/dW and dL/db to the parameters' gradients.
  void backward(const Tensor& dy, Tensor* dx, bool weight_gradients);

  Shape output_shape(const Shape& input) const;
  const Conv2dOptions& options() const { return options_; }
  int in_channels() const { return in_; }
  int out_channels() const { return out_; }
  // Multiply-adds ×2 of one forward for an input of this shape.
  double forward_flops(const Shape& input) const;
  std::vector<Parameter*> parameters();
  // The number format of the products of the Winograd correlations, the im2col and 1×1 products
  // and the gather-form input gradient (core/nn/precision.h); the other paths (weight gradients,
  // narrow and space-to-depth convolutions, scatter-form input gradients) are fp32 whatever it
  // says. fp32 until set.
  void set_precision(Precision precision) { precision_ = precision; }
  Precision precision() const { return precision_; }

  Parameter weight, bias;

 private:
  struct Workspace {
    Eigen::VectorXf columns, column_gradient, input_gradient;
    MatrixXfR weight_gradient;
    std::vector<uint32_t> packed_columns;  // bf16: a band's columns as the right operand
  };
  struct Band {
    int sample, first_row, rows;
  };
  // Per kernel tap and input row (or column): the output rows (columns) whose tap reads it,
  // padding included (a replicated or wrapped border position reads several), as CSR lists.
  struct TapLists {
    std::vector<int> offsets, sources;  // entries of (tap, i): sources[offsets[t·n + i] …]
    // Per tap: the contiguous [begin, end) of positions that read exactly output i + pad − tap.
    std::vector<std::pair<int, int>> interior;
  };

  void check_input(const Shape& input) const;
  void plan_bands(const Shape& input);
  bool is_pointwise() const;
  bool is_dilated() const;
  // Whether forward and input gradient for this input run as Winograd correlations.
  bool uses_winograd(const Shape& input) const;
  void plan_winograd(const Shape& input);
  // Column matrix (K × rows·Wo, K = in·kh·kw) of one band of sample `b` of x.
  void gather_columns(const Tensor& x, const Band& band, float* columns) const;
  // Adjoint of gather_columns: adds the columns' gradient into one sample's input gradient.
  void scatter_columns(const float* column_gradient, const Band& band,
                       float* sample_gradient) const;
  void accumulate_weight_gradients(const Tensor& dy);
  // dx for stride 1 (gather form) and for any stride (scatter form, per-thread copies at small
  // batches).
  void input_gradient_gather(const Tensor& dy, Tensor& dx);
  void input_gradient_scatter(const Tensor& dy, Tensor& dx);
  void plan_input_gradient(const Shape& input);
  static TapLists tap_lists(int input_size, int output_size, int kernel, int pad, PaddingMode mode);
  void scatter_band(const Tensor& dy, const Band& band, Workspace& work,
                    float* sample_gradient) const;
  // The output-gradient column matrix (out·kh·kw × rows·W) of one band of input rows.
  void gather_output_gradient(const Tensor& dy, const Band& band, float* columns) const;

  int in_, out_;
  Conv2dOptions options_;
  Precision precision_ = Precision::fp32;
  Bf16PackedMatrix packed_weight_;             // bf16 forward products: out × (in·kh·kw)
  Bf16PackedMatrix packed_transposed_weight_;  // bf16 gather-form input gradient
  const Tensor* input_ = nullptr;
  Shape output_;
  std::vector<Band> bands_;
  int bands_per_sample_ = 0;
  // Per output column and kernel column: the input column read, or −1 for a zero.
  std::vector<int> column_source_;
  std::vector<std::pair<int, int>> interior_;  // per kernel column: contiguous [begin, end)
  std::vector<Workspace> workspaces_;
  // Gather-form input gradient: bands of input rows, tap lists, the kernel as
  // in × (out·kh·kw) (entry (ci, (co, ky, kx)) = weight(co, ci, ky, kx)).
  std::vector<Band> input_bands_;
  TapLists row_taps_, column_taps_;
  Shape planned_input_;
  MatrixXfR transposed_weight_;
  // Winograd path: the kernel and its adjoint transformed, and where they read and write.
  Winograd3x3 winograd_forward_, winograd_adjoint_;
  WinogradPlan forward_plan_, adjoint_plan_;
  Shape winograd_input_;
  // Space-to-depth path: the stride-1 form (its weights rearranged from ours at every forward),
  // its input X and X's gradient, and its weight gradient arranged back.
  std::unique_ptr<Conv2d> depth_conv_;
  Tensor depth_input_, depth_gradient_, depth_weight_gradient_;
  // Few-input-channel input gradient: the kernel flipped and transposed (in × out × kh × kw).
  Tensor adjoint_weight_;
};

}  // namespace meshinv::nn
