#include "core/nn/winograd3x3.h"

#include <omp.h>

#include <algorithm>
#include <cstring>

#include "geometry/error.h"

namespace meshinv::nn {
namespace {

constexpr int kTile = 4;                          // outputs per tile side: F(4×4, 3×3)
constexpr int kInputTile = kTile + 2;             // inputs per tile side
constexpr int kPoints = kInputTile * kInputTile;  // transformed positions, one GEMM each
// Tiles per band: enough columns for an efficient GEMM (U_k is out × in, up to 256 × 256), few
// enough that a band's transformed input and products stay within a few MiB (bench:
// generator_bench BM_Conv, docs/performance.md).
constexpr int kTilesPerBand = 128;

using ConstMatrixMap = Eigen::Map<const MatrixXfR>;
using MatrixMap = Eigen::Map<MatrixXfR>;
using ArrayMap = Eigen::Map<Eigen::ArrayXf>;
using ConstArrayMap = Eigen::Map<const Eigen::ArrayXf>;

// G g Gᵀ of one 3×3 kernel g (row-major), in double: the 1/6 and 1/24 of G would otherwise round
// twice.
void transform_kernel(const double g[9], double u[kPoints]) {
  const auto column = [](const double* v, int stride, double* out) {  // G · (v0, v1, v2)
    const double a = v[0], b = v[stride], c = v[2 * stride];
    out[0] = a / 4.0;
    out[1] = -(a + b + c) / 6.0;
    out[2] = -(a - b + c) / 6.0;
    out[3] = a / 24.0 + b / 12.0 + c / 6.0;
    out[4] = a / 24.0 - b / 12.0 + c / 6.0;
    out[5] = c;
  };
  double left[kInputTile * 3];  // G g: 6 × 3
  for (int e = 0; e < 3; ++e) {
    double out[kInputTile];
    column(g + e, 3, out);
    for (int k = 0; k < kInputTile; ++k) left[k * 3 + e] = out[k];
  }
  for (int k = 0; k < kInputTile; ++k) column(left + k * 3, 1, u + k * kInputTile);
}

// Bᵀ d, elementwise over arrays: d(a) gives input row a < 6, v(k) output row k < 6.
template <typename Input, typename Output>
inline void input_1d(const Input& d, const Output& v) {
  v(0) = 4.0f * d(0) - 5.0f * d(2) + d(4);
  v(1) = (d(3) + d(4)) - 4.0f * (d(1) + d(2));
  v(2) = (d(4) - d(3)) + 4.0f * (d(1) - d(2));
  v(3) = (d(4) - d(2)) + 2.0f * (d(3) - d(1));
  v(4) = (d(4) - d(2)) - 2.0f * (d(3) - d(1));
  v(5) = 4.0f * d(1) - 5.0f * d(3) + d(5);
}

// The epilogue on the `count` results r of one line of output channel o, whose per-sample
// constants are at `sample_channel` (b·O + o). Two loops rather than a test per element, so
// that each vectorises.
void apply_epilogue(const WinogradEpilogue& e, int sample_channel, int o, const float* r, int count,
                    float* normalized, float* y, const float* residual) {
  const float mean = e.mean[o], inverse_std = e.inverse_std[o];
  const float scale = e.scale[sample_channel], shift = e.shift[sample_channel], slope = e.slope;
  // The same operations in the same order as BatchNorm::forward, ConditionalBatchNorm::forward
  // and leaky_relu, so the fused path rounds as the separate passes do.
  const auto activation = [&](int j) {
    const float xhat = (r[j] - mean) * inverse_std;
    normalized[j] = xhat;
    const float a = xhat * scale + shift;
    return a > 0.0f ? a : slope * a;
  };
  if (residual) {
    for (int j = 0; j < count; ++j) y[j] = activation(j) + residual[j];
  } else {
    for (int j = 0; j < count; ++j) y[j] = activation(j);
  }
}

}  // namespace

void Winograd3x3::check_epilogue(const WinogradEpilogue& epilogue, const Tensor& y) const {
  if (!identity_destination_)
    throw Error("winograd: an epilogue needs a plan that stores each column in its own");
  if (!epilogue.normalized || epilogue.normalized->shape() != y.shape() ||
      (epilogue.residual && epilogue.residual->shape() != y.shape())) {
    throw Error("winograd: the epilogue's tensors must have the output's shape " +
                y.shape().to_string());
  }
}

void Winograd3x3::set_kernel(const Tensor& weight, bool adjoint) {
  const Shape s = weight.shape();
  if (s.h != 3 || s.w != 3) throw Error("winograd: the kernel must be 3 × 3, got " + s.to_string());
  const size_t count = size_t(weight.size());
  if (adjoint == adjoint_ && source_weights_.size() == count &&
      std::memcmp(source_weights_.data(), weight.data(), count * sizeof(float)) == 0) {
    return;
  }
  source_weights_.assign(weight.data(), weight.data() + count);
  adjoint_ = adjoint;
  out_ = adjoint ? s.c : s.n;
  in_ = adjoint ? s.n : s.c;
  kernel_.resize(size_t(kPoints) * out_ * in_);
  const size_t matrix = size_t(out_) * in_;
  for (int o = 0; o < s.n; ++o) {
    for (int c = 0; c < s.c; ++c) {
      const float* w = weight.data() + (size_t(o) * s.c + c) * 9;
      double g[9], u[kPoints];
      for (int i = 0; i < 9; ++i) g[i] = adjoint ? w[8 - i] : w[i];
      transform_kernel(g, u);
      const size_t entry = adjoint ? size_t(c) * in_ + o : size_t(o) * in_ + c;
      for (int k = 0; k < kPoints; ++k) kernel_[k * matrix + entry] = float(u[k]);
    }
  }
}

void Winograd3x3::input_transform(const Tensor& x, const Band& band, Workspace& work) const {
  const int padded_w = tiles_w_ * kTile + 2;
  // Row buffers hold whole groups of four (the de-interleave below reads 4 (tiles_w + 1)).
  const int phase_stride = kTile * (tiles_w_ + 1);
  const Eigen::Index tiles = Eigen::Index(band.tile_rows) * tiles_w_;
  const Eigen::Index point_stride = Eigen::Index(in_) * tiles;
  const int* columns = tile_columns_source_.data();
  const int begin = copied_columns_.first, end = copied_columns_.second;
  for (int c = 0; c < in_; ++c) {
    const float* plane = x.plane(band.sample, c);
    for (int tr = 0; tr < band.tile_rows; ++tr) {
      const int ty = band.first_tile_row + tr;
      float* rows = work.rows.data();
      for (int a = 0; a < kInputTile; ++a) {
        float* row = rows + a * phase_stride;
        const int source = tile_rows_source_[size_t(ty * kTile + a)];
        if (source < 0) {
          std::fill(row, row + padded_w, 0.0f);
          continue;
        }
        const float* in = plane + Eigen::Index(source) * x.w();
        for (int j = 0; j < begin; ++j) row[j] = columns[j] >= 0 ? in[columns[j]] : 0.0f;
        if (end > begin)
          std::memcpy(row + begin, in + columns[begin], sizeof(float) * (end - begin));
        for (int j = std::max(begin, end); j < padded_w; ++j)
          row[j] = columns[j] >= 0 ? in[columns[j]] : 0.0f;
      }
      // Bᵀ along the rows, all columns at once (Eigen arrays: vectorised).
      float* rt = work.row_transform.data();
      input_1d([&](int a) { return ConstArrayMap(rows + a * phase_stride, phase_stride); },
               [&](int k) { return ArrayMap(rt + k * phase_stride, phase_stride); });
      // B along the columns, per tile. Tile t reads columns 4t … 4t + 5, i.e. the four phases
      // P_e[t] = line[4t + e] at t and P_0, P_1 at t + 1: a 4-way de-interleave (vectorised as
      // a group of four) makes every read contiguous.
      float* out = work.transformed.data() + Eigen::Index(c) * tiles + Eigen::Index(tr) * tiles_w_;
      const int phase_w = tiles_w_ + 1;
      for (int k1 = 0; k1 < kInputTile; ++k1) {
        const float* line = rt + k1 * phase_stride;
        float* __restrict p0 = work.deinterleaved.data();
        float* __restrict p1 = p0 + phase_w;
        float* __restrict p2 = p1 + phase_w;
        float* __restrict p3 = p2 + phase_w;
        for (int t = 0; t < phase_w; ++t) {
          p0[t] = line[4 * t];
          p1[t] = line[4 * t + 1];
          p2[t] = line[4 * t + 2];
          p3[t] = line[4 * t + 3];
        }
        float* v = out + Eigen::Index(k1 * kInputTile) * point_stride;
        const float* phases[] = {p0, p1, p2, p3};
        input_1d([&](int e) { return ConstArrayMap(phases[e % kTile] + e / kTile, tiles_w_); },
                 [&](int k) { return ArrayMap(v + k * point_stride, tiles_w_); });
      }
    }
  }
}

void Winograd3x3::output_transform(const Band& band, Workspace& work, Tensor& y) const {
  const int line_w = tiles_w_ * kTile;
  const Eigen::Index tiles = Eigen::Index(band.tile_rows) * tiles_w_;
  const Eigen::Index point_stride = Eigen::Index(out_) * tiles;
  float* z = work.deinterleaved.data();  // 6 × 4 × tiles_w: Aᵀ along the second index
  float* lines = work.lines.data();      // 4 × line_w
  for (int o = 0; o < out_; ++o) {
    for (int tr = 0; tr < band.tile_rows; ++tr) {
      const float* products =
          work.products.data() + Eigen::Index(o) * tiles + Eigen::Index(tr) * tiles_w_;
      for (int k1 = 0; k1 < kInputTile; ++k1) {
        const float* p = products + Eigen::Index(k1 * kInputTile) * point_stride;
        float* zk = z + k1 * kTile * tiles_w_;
        const auto m = [&](int k2) { return ConstArrayMap(p + k2 * point_stride, tiles_w_); };
        const auto out = [&](int s) { return ArrayMap(zk + s * tiles_w_, tiles_w_); };
        out(0) = m(0) + m(1) + m(2) + m(3) + m(4);
        out(1) = (m(1) - m(2)) + 2.0f * (m(3) - m(4));
        out(2) = (m(1) + m(2)) + 4.0f * (m(3) + m(4));
        out(3) = (m(1) - m(2)) + 8.0f * (m(3) - m(4)) + m(5);
      }
      // Aᵀ along k1 for each column s: the output rows r of every tile, as arrays over t.
      float* outputs = work.tile_outputs.data();  // (r, s) × tiles_w
      const int zs = kTile * tiles_w_;            // stride between k1 in z
      for (int s = 0; s < kTile; ++s) {
        const auto m = [&](int k1) { return ConstArrayMap(z + k1 * zs + s * tiles_w_, tiles_w_); };
        const auto out = [&](int r) {
          return ArrayMap(outputs + (r * kTile + s) * tiles_w_, tiles_w_);
        };
        out(0) = m(0) + m(1) + m(2) + m(3) + m(4);
        out(1) = (m(1) - m(2)) + 2.0f * (m(3) - m(4));
        out(2) = (m(1) + m(2)) + 4.0f * (m(3) + m(4));
        out(3) = (m(1) - m(2)) + 8.0f * (m(3) - m(4)) + m(5);
      }
      // Interleave the four columns of each tile into the output lines (a group of four
      // stores, vectorised like the input's de-interleave).
      for (int r = 0; r < kTile; ++r) {
        const float* __restrict q0 = outputs + r * kTile * tiles_w_;
        const float* __restrict q1 = q0 + tiles_w_;
        const float* __restrict q2 = q1 + tiles_w_;
        const float* __restrict q3 = q2 + tiles_w_;
        float* __restrict line = lines + r * line_w;
        for (int t = 0; t < tiles_w_; ++t) {
          line[4 * t] = q0[t];
          line[4 * t + 1] = q1[t];
          line[4 * t + 2] = q2[t];
          line[4 * t + 3] = q3[t];
        }
      }
      store_lines(band, tr, o, lines, y);
    }
  }
}

void Winograd3x3::store_lines(const Band& band, int tile_row, int o, const float* lines,
                              Tensor& y) const {
  const WinogradPlan& plan = *plan_;
  const int line_w = tiles_w_ * kTile;
  for (int r = 0; r < kTile; ++r) {
    const int i = (band.first_tile_row + tile_row) * kTile + r;
    if (i >= plan.out_h) break;
    const float* line = lines + r * line_w;
    const Eigen::Index offset = Eigen::Index(i) * y.w();
    float* destination = y.plane(band.sample, o) + offset;
    if (epilogue_) {
      const Tensor* residual = epilogue_->residual;
      apply_epilogue(*epilogue_, band.sample * out_ + o, o, line, plan.out_w,
                     epilogue_->normalized->plane(band.sample, o) + offset, destination,
                     residual ? residual->plane(band.sample, o) + offset : nullptr);
      continue;
    }
    if (identity_destination_) {
      std::memcpy(destination, line, sizeof(float) * size_t(plan.out_w));
      continue;
    }
    for (int j = 0; j < plan.out_w; ++j) {
      const int d = plan.destination[size_t(j)];
      if (d >= 0 && !plan.accumulate[size_t(j)]) destination[d] = line[j];
    }
    for (int j = 0; j < plan.out_w; ++j) {
      const int d = plan.destination[size_t(j)];
      if (d >= 0 && plan.accumulate[size_t(j)]) destination[d] += line[j];
    }
  }
}

void Winograd3x3::correlate(const Tensor& x, const WinogradPlan& plan, Tensor& y,
                            const WinogradEpilogue* epilogue) {
  if (x.c() != in_ || y.c() != out_ || y.n() != x.n() || y.h() != plan.out_h) {
    throw Error("winograd: input " + x.shape().to_string() + " and output " +
                y.shape().to_string() + " do not fit the kernel (" + std::to_string(out_) + " × " +
                std::to_string(in_) + ") and plan");
  }
  plan_ = &plan;
  identity_destination_ = true;
  for (int j = 0; j < plan.out_w && identity_destination_; ++j)
    identity_destination_ = plan.destination[size_t(j)] == j && !plan.accumulate[size_t(j)];
  if (epilogue) check_epilogue(*epilogue, y);
  epilogue_ = epilogue;
  tiles_h_ = (plan.out_h + kTile - 1) / kTile;
  tiles_w_ = (plan.out_w + kTile - 1) / kTile;
  const auto extend = [](const std::vector<int>& map, int size) {
    std::vector<int> result(size_t(size), -1);
    std::copy(map.begin(), map.begin() + std::min<ptrdiff_t>(ptrdiff_t(map.size()), size),
              result.begin());
    return result;
  };
  tile_rows_source_ = extend(plan.rows, tiles_h_ * kTile + 2);
  tile_columns_source_ = extend(plan.columns, tiles_w_ * kTile + 2);
  // The longest run of padded columns reading consecutive x columns: gathered as one copy.
  copied_columns_ = {0, 0};
  for (int j = 0; j < int(tile_columns_source_.size());) {
    int k = j + 1;
    if (tile_columns_source_[size_t(j)] >= 0) {
      while (k < int(tile_columns_source_.size()) &&
             tile_columns_source_[size_t(k)] == tile_columns_source_[size_t(k - 1)] + 1)
        ++k;
      if (k - j > copied_columns_.second - copied_columns_.first) copied_columns_ = {j, k};
    }
    j = k;
  }

  const int threads = omp_get_max_threads();
  int tile_rows = std::clamp(kTilesPerBand / tiles_w_, 1, tiles_h_);
  // At least one band per thread where the rows allow it.
  const int bands_wanted = (threads + x.n() - 1) / x.n();
  tile_rows = std::min(tile_rows, std::max(1, (tiles_h_ + bands_wanted - 1) / bands_wanted));
  bands_.clear();
  for (int b = 0; b < x.n(); ++b) {
    for (int ty = 0; ty < tiles_h_; ty += tile_rows)
      bands_.push_back({b, ty, std::min(tile_rows, tiles_h_ - ty)});
  }
  const size_t band_tiles = size_t(tile_rows) * tiles_w_;
  const size_t phase_stride = size_t(tiles_w_ + 1) * kTile;
  const size_t matrix = size_t(out_) * in_;
#pragma omp parallel for schedule(dynamic) if (bands_.size() > 1)
  for (size_t j = 0; j < bands_.size(); ++j) {
    const Band& band = bands_[j];
    // One workspace per thread shared by every layer (they run one after another): the
    // buffers are sized for the largest layer once instead of per layer object, and are not
    // page-faulted afresh by each layer.
    static thread_local Workspace work;
    const auto grow = [](std::vector<float>& buffer, size_t size) {
      if (buffer.size() < size) buffer.resize(size);
    };
    grow(work.rows, kInputTile * phase_stride);
    grow(work.row_transform, kInputTile * phase_stride);
    grow(work.deinterleaved, kInputTile * std::max<size_t>(kTile, kInputTile) * tiles_w_);
    grow(work.transformed, kPoints * size_t(in_) * band_tiles);
    grow(work.products, kPoints * size_t(out_) * band_tiles);
    grow(work.lines, kTile * size_t(tiles_w_) * kTile);
    grow(work.tile_outputs, kTile * size_t(tiles_w_) * kTile);
    const Eigen::Index tiles = Eigen::Index(band.tile_rows) * tiles_w_;
    input_transform(x, band, work);
    for (int k = 0; k < kPoints; ++k) {
      MatrixMap(work.products.data() + k * out_ * tiles, out_, tiles).noalias() =
          ConstMatrixMap(kernel_.data() + k * matrix, out_, in_) *
          ConstMatrixMap(work.transformed.data() + k * in_ * tiles, in_, tiles);
    }
    output_transform(band, work, y);
  }
}

}  // namespace meshinv::nn
