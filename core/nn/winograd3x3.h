#pragma once
// Winograd minimal filtering F(4×4, 3×3) (Lavin & Gray, "Fast Algorithms for Convolutional Neural
// Networks", 2016) for the stride-1 3×3 correlations of the generator's ResBlocks: each 4×4 output
// tile costs 36 multiplies per channel pair instead of 144. With x split into 6×6 input tiles
// (overlapping by 2), V = Bᵀ d B per tile and channel, U = G g Gᵀ per kernel, and the output tile
// Aᵀ (Σ_c U ⊙ V) A; the sum over channels is, for each of the 36 transformed positions k, one
// GEMM M_k (out × tiles) = U_k (out × in) · V_k (in × tiles) over a band of tile rows.
//
// The padding of the layer is folded into the tile gather (an index map per padded row and
// column, −1 reading a zero) and, for the input gradient, the padding's adjoint into the store (a
// destination column per result column, several result columns adding into one). So the same
// routine runs a layer's forward and its input gradient (a correlation of the output gradient with
// the flipped, transposed kernel: `set_kernel(..., adjoint = true)`).
//
// Float rounding differs from the direct product (the transforms mix taps with weights up to 8 and
// 1/24): the relative error against the direct convolution is ~1e-6 of the output scale, see
// tests/core/nn/winograd3x3_test.cpp and docs/performance.md.
#include <utility>
#include <vector>

#include "core/nn/precision.h"
#include "core/nn/tensor.h"

namespace meshinv::nn {

// Where the correlation reads and writes, for one input/output size.
struct WinogradPlan {
  int out_h = 0, out_w = 0;  // size of the result
  // rows[i + a] (i < out_h, a < 3): the x row the result row i reads through kernel row a, −1 for
  // a zero; likewise columns (out_w + 2 entries).
  std::vector<int> rows, columns;
  // Per result column: the y column it goes to (−1: dropped), and whether it adds into a column
  // another result column of the same row assigned (then it must come after that one in the row).
  std::vector<int> destination;
  std::vector<char> accumulate;
};

// An inference-mode batch norm, per-sample affine map and LeakyReLU (ConditionalBatchNorm →
// LeakyReLU, core/prior/res_block_up.h), and optionally a residual, applied to each result r of
// output channel o in sample b as correlate stores it — so the result is written once instead of
// being re-read and re-written by the separate passes:
//   normalized = (r − mean[o]) · inverse_std[o]
//   y = LeakyReLU(scale[b·O + o] · normalized + shift[b·O + o]) (+ residual)
struct WinogradEpilogue {
  const float* mean = nullptr;         // per output channel
  const float* inverse_std = nullptr;  // per output channel
  const float* scale = nullptr;        // per sample and output channel
  const float* shift = nullptr;        // per sample and output channel
  float slope = 0.0f;
  Tensor* normalized = nullptr;      // the shape of y: what the batch norm's backward reads
  const Tensor* residual = nullptr;  // the shape of y, or null; may be y itself
};

class Winograd3x3 {
 public:
  // weight: out × in × 3 × 3 (PyTorch layout). Keeps the 36 transformed matrices U_k: out × in,
  // or, with `adjoint`, in × out of the flipped kernel g'(c, o, a, e) = g(o, c, 2 − a, 2 − e),
  // which correlates an output gradient into an input gradient. Recomputes them only when the
  // weights (bitwise) or the precision differ from those of the last call: an inference run
  // transforms once. With bf16 the channel sums take bf16 operands (nn/bf16_products.h): U_k is
  // packed once here, each band's V_k per product.
  void set_kernel(const Tensor& weight, bool adjoint, Precision precision = Precision::fp32);

  // x: N × C × H × W with C the kernel's input count → y(b, o, i, destination[j]) =
  // Σ_c Σ_{a,e<3} g(o, c, a, e) · x(b, c, rows[i + a], columns[j + e]) for i < out_h, j < out_w.
  // y must already have shape N × O × out_h × W' (W' > every destination); columns of y that no
  // result column assigns are left as they are. With an epilogue, y and epilogue->normalized
  // receive its values instead; the plan must then store each result column in its own column.
  void correlate(const Tensor& x, const WinogradPlan& plan, Tensor& y,
                 const WinogradEpilogue* epilogue = nullptr);

  int in_channels() const { return in_; }
  int out_channels() const { return out_; }

 private:
  struct Workspace {
    std::vector<float> rows, transformed, products, lines;
    std::vector<uint32_t> packed_transformed;  // one V_k in bf16 pairs
  };
  struct Band {
    int sample, first_tile_row, tile_rows;
  };
  // Result columns [from, from + length) go to y columns [to, to + length): the plan's destination
  // map as runs, assigning runs before adding ones.
  struct StoreRun {
    int from, to, length;
    bool accumulate;
  };
  static std::vector<StoreRun> store_runs(const WinogradPlan& plan);
  void input_transform(const Tensor& x, const Band& band, Workspace& work) const;
  void output_transform(const Band& band, Workspace& work, Tensor& y) const;
  // M_k = U_k V_k for the 36 positions of one band.
  void channel_sums(Eigen::Index tiles, Workspace& work) const;
  // Stores the four result lines (line_w apart) of tile row `tile_row` of a band for output
  // channel o into y (through the plan's destinations, or the epilogue).
  void store_lines(const Band& band, int tile_row, int o, const float* lines, int line_w,
                   Tensor& y) const;
  void check_epilogue(const WinogradEpilogue& epilogue, const Tensor& y) const;

  int in_ = 0, out_ = 0;  // of the transformed kernel (swapped for an adjoint one)
  std::vector<float> source_weights_;
  bool adjoint_ = false;
  Precision precision_ = Precision::fp32;
  // 36 × out × in, row-major per k.
  std::vector<float, Eigen::aligned_allocator<float>> kernel_;
  // With bf16: the 36 U_k packed (packed_kernel_words_ each).
  std::vector<uint32_t> packed_kernel_;
  size_t packed_kernel_words_ = 0;
  // Per call: tile counts, the extended gather maps (tiles·4 + 2 entries), the bands.
  const WinogradPlan* plan_ = nullptr;
  const WinogradEpilogue* epilogue_ = nullptr;
  int tiles_h_ = 0, tiles_w_ = 0;
  std::vector<int> tile_rows_source_, tile_columns_source_;
  std::pair<int, int> copied_columns_;  // [begin, end) of padded columns gathered as one copy
  std::vector<StoreRun> store_runs_;
  std::vector<Band> bands_;
};

}  // namespace meshinv::nn
