#include "core/nn/winograd3x3.h"

#include <omp.h>

#include <algorithm>
#include <cstring>

#include "core/nn/bf16_products.h"
#include "geometry/float_lanes.h"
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

// The 36 transformed positions of a band lie one matrix apart, channels × tiles floats, a multiple
// of 4 KiB for the generator's layers: 36 streams that far apart fall into the same L1 sets and
// evict each other before the transforms' stores and loads complete. One cache line more between
// consecutive matrices spreads them over 36 sets.
constexpr Eigen::Index kPointGap = 16;
Eigen::Index point_stride(int channels, Eigen::Index tiles) { return channels * tiles + kPointGap; }

using ConstMatrixMap = Eigen::Map<const MatrixXfR>;
using MatrixMap = Eigen::Map<MatrixXfR>;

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

// Bᵀ d, elementwise (over lanes of tiles): d(a) gives input row a < 6, v(k) output row k < 6.
template <typename Input, typename Output>
inline void input_1d(const Input& d, const Output& v) {
  v(0) = 4.0f * d(0) - 5.0f * d(2) + d(4);
  v(1) = (d(3) + d(4)) - 4.0f * (d(1) + d(2));
  v(2) = (d(4) - d(3)) + 4.0f * (d(1) - d(2));
  v(3) = (d(4) - d(2)) + 2.0f * (d(3) - d(1));
  v(4) = (d(4) - d(2)) - 2.0f * (d(3) - d(1));
  v(5) = 4.0f * d(1) - 5.0f * d(3) + d(5);
}

// 16 tiles side by side, one per lane of a FloatLanes (geometry/float_lanes.h).
constexpr int kGroup = kFloatLanes;

// Floats per gathered input row: whole groups of 16 tiles plus the 16 the last group's phases 4
// and 5 load.
int input_row_stride(int tiles_w) {
  return (tiles_w + kGroup - 1) / kGroup * kGroup * kTile + kGroup;
}

// Aᵀ m for six values m → four outputs.
inline void output_1d(const FloatLanes* m, FloatLanes* out) {
  const FloatLanes a = m[1] + m[2], b = m[1] - m[2], c = m[3] + m[4], d = m[3] - m[4];
  out[0] = m[0] + a + c;
  out[1] = b + 2.0f * d;
  out[2] = a + 4.0f * c;
  out[3] = b + 8.0f * d + m[5];
}

// The 4 × 4 outputs Aᵀ M A of 16 consecutive tiles, M(k1, k2) at products + (6 k1 + k2)·stride,
// written as the tiles' four output rows: row r to lines + r·line_w, 64 columns each (tile t's
// columns 4t … 4t + 3). The transposes run in registers: lane t of output (r, s) goes to column
// 4t + s.
void output_tiles(const float* products, Eigen::Index stride, float* lines, int line_w) {
  FloatLanes z[kInputTile][kTile];  // Aᵀ along k2, per k1
  for (int k1 = 0; k1 < kInputTile; ++k1) {
    FloatLanes m[kInputTile];
    for (int k2 = 0; k2 < kInputTile; ++k2)
      m[k2] = load_lanes(products + (k1 * kInputTile + k2) * stride);
    output_1d(m, z[k1]);
  }
  FloatLanes out[kTile][kTile];  // (r, s)
  for (int s = 0; s < kTile; ++s) {
    FloatLanes column[kInputTile], rows[kTile];
    for (int k1 = 0; k1 < kInputTile; ++k1) column[k1] = z[k1][s];
    output_1d(column, rows);
    for (int r = 0; r < kTile; ++r) out[r][s] = rows[r];
  }
  const IntLanes pairs_low = {0, 16, 1, 17, 2, 18, 3, 19, 4, 20, 5, 21, 6, 22, 7, 23};
  const IntLanes pairs_high = {8, 24, 9, 25, 10, 26, 11, 27, 12, 28, 13, 29, 14, 30, 15, 31};
  const IntLanes quads_low = {0, 1, 16, 17, 2, 3, 18, 19, 4, 5, 20, 21, 6, 7, 22, 23};
  const IntLanes quads_high = {8, 9, 24, 25, 10, 11, 26, 27, 12, 13, 28, 29, 14, 15, 30, 31};
  for (int r = 0; r < kTile; ++r) {
    const FloatLanes s01_low = __builtin_shuffle(out[r][0], out[r][1], pairs_low);
    const FloatLanes s01_high = __builtin_shuffle(out[r][0], out[r][1], pairs_high);
    const FloatLanes s23_low = __builtin_shuffle(out[r][2], out[r][3], pairs_low);
    const FloatLanes s23_high = __builtin_shuffle(out[r][2], out[r][3], pairs_high);
    float* line = lines + r * line_w;
    store_lanes(__builtin_shuffle(s01_low, s23_low, quads_low), line);
    store_lanes(__builtin_shuffle(s01_low, s23_low, quads_high), line + kGroup);
    store_lanes(__builtin_shuffle(s01_high, s23_high, quads_low), line + 2 * kGroup);
    store_lanes(__builtin_shuffle(s01_high, s23_high, quads_high), line + 3 * kGroup);
  }
}

// Bᵀ d B of 16 consecutive tiles of one channel: `rows` holds the six input rows of the tile row
// (`row_stride` apart; tile t reads columns 4t … 4t + 5, and each row has 16 readable floats past
// the group), V(k1, k2) goes to transformed + (6 k1 + k2)·stride, the first `count` lanes.
void input_tiles(const float* rows, int row_stride, int count, float* transformed,
                 Eigen::Index stride) {
  // Column e of tile t is row[4t + e]: four phases by two rounds of two-register shuffles, the
  // phases 4 and 5 as phases 0 and 1 one tile on.
  const IntLanes even_pairs = {0, 4, 8, 12, 16, 20, 24, 28, 1, 5, 9, 13, 17, 21, 25, 29};
  const IntLanes odd_pairs = {2, 6, 10, 14, 18, 22, 26, 30, 3, 7, 11, 15, 19, 23, 27, 31};
  const IntLanes low_halves = {0, 1, 2, 3, 4, 5, 6, 7, 16, 17, 18, 19, 20, 21, 22, 23};
  const IntLanes high_halves = {8, 9, 10, 11, 12, 13, 14, 15, 24, 25, 26, 27, 28, 29, 30, 31};
  const IntLanes next_tile = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
  const IntLanes next_tile_odd = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 17};
  FloatLanes w[kInputTile][kInputTile];  // B along the columns, per input row a
  for (int a = 0; a < kInputTile; ++a) {
    const float* row = rows + a * row_stride;
    const FloatLanes l0 = load_lanes(row), l1 = load_lanes(row + kGroup),
                l2 = load_lanes(row + 2 * kGroup), l3 = load_lanes(row + 3 * kGroup),
                l4 = load_lanes(row + 4 * kGroup);
    const FloatLanes first01 = __builtin_shuffle(l0, l1, even_pairs);
    const FloatLanes second01 = __builtin_shuffle(l2, l3, even_pairs);
    const FloatLanes first23 = __builtin_shuffle(l0, l1, odd_pairs);
    const FloatLanes second23 = __builtin_shuffle(l2, l3, odd_pairs);
    FloatLanes d[kInputTile];
    d[0] = __builtin_shuffle(first01, second01, low_halves);
    d[1] = __builtin_shuffle(first01, second01, high_halves);
    d[2] = __builtin_shuffle(first23, second23, low_halves);
    d[3] = __builtin_shuffle(first23, second23, high_halves);
    d[4] = __builtin_shuffle(d[0], l4, next_tile);
    d[5] = __builtin_shuffle(d[1], l4, next_tile_odd);
    input_1d([&](int e) -> const FloatLanes& { return d[e]; }, [&](int k) -> FloatLanes& { return w[a][k]; });
  }
  for (int k2 = 0; k2 < kInputTile; ++k2) {
    FloatLanes v[kInputTile];
    input_1d([&](int a) -> const FloatLanes& { return w[a][k2]; },
             [&](int k) -> FloatLanes& { return v[k]; });
    for (int k1 = 0; k1 < kInputTile; ++k1) {
      float* out = transformed + (k1 * kInputTile + k2) * stride;
      if (count == kGroup) {
        store_lanes(v[k1], out);
      } else {
        std::memcpy(out, &v[k1], sizeof(float) * size_t(count));
      }
    }
  }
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
  // Result column j must go to y column j, assigned: one store run over the whole row.
  const bool identity_destination = store_runs_.size() == 1 && store_runs_[0].from == 0 &&
                                    store_runs_[0].to == 0 &&
                                    store_runs_[0].length == plan_->out_w &&
                                    !store_runs_[0].accumulate;
  if (!identity_destination) {
    throw Error("winograd: an epilogue needs a plan that stores each column in its own");
  }
  if (!epilogue.normalized || epilogue.normalized->shape() != y.shape() ||
      (epilogue.residual && epilogue.residual->shape() != y.shape())) {
    throw Error("winograd: the epilogue's tensors must have the output's shape " +
                y.shape().to_string());
  }
}

void Winograd3x3::set_kernel(const Tensor& weight, bool adjoint, Precision precision) {
  const Shape s = weight.shape();
  if (s.h != 3 || s.w != 3) throw Error("winograd: the kernel must be 3 × 3, got " + s.to_string());
  const size_t count = size_t(weight.size());
  if (adjoint == adjoint_ && precision == precision_ && source_weights_.size() == count &&
      std::memcmp(source_weights_.data(), weight.data(), count * sizeof(float)) == 0) {
    return;
  }
  source_weights_.assign(weight.data(), weight.data() + count);
  adjoint_ = adjoint;
  precision_ = precision;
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
  packed_kernel_.clear();
  if (precision == Precision::bf16) {
    packed_kernel_words_ = bf16::packed_left_words(out_, in_);
    packed_kernel_.resize(kPoints * packed_kernel_words_);
    for (int k = 0; k < kPoints; ++k) {
      bf16::pack_left(kernel_.data() + k * matrix, out_, in_, in_,
                      packed_kernel_.data() + k * packed_kernel_words_);
    }
  }
}

void Winograd3x3::channel_sums(Eigen::Index tiles, Workspace& work) const {
  const size_t matrix = size_t(out_) * in_;
  for (int k = 0; k < kPoints; ++k) {
    float* products = work.products.data() + k * point_stride(out_, tiles);
    const float* transformed = work.transformed.data() + k * point_stride(in_, tiles);
    if (precision_ == Precision::bf16) {
      bf16::pack_right(transformed, in_, int(tiles), int(tiles), work.packed_transformed.data());
      bf16::multiply(packed_kernel_.data() + k * packed_kernel_words_, out_, in_,
                     work.packed_transformed.data(), int(tiles), products, int(tiles));
      continue;
    }
    MatrixMap(products, out_, tiles).noalias() =
        ConstMatrixMap(kernel_.data() + k * matrix, out_, in_) *
        ConstMatrixMap(transformed, in_, tiles);
  }
}

void Winograd3x3::input_transform(const Tensor& x, const Band& band, Workspace& work) const {
  const int padded_w = tiles_w_ * kTile + 2;
  const int groups = (tiles_w_ + kGroup - 1) / kGroup;
  const int row_stride = input_row_stride(tiles_w_);
  const Eigen::Index tiles = Eigen::Index(band.tile_rows) * tiles_w_;
  const Eigen::Index stride = point_stride(in_, tiles);
  const int* columns = tile_columns_source_.data();
  const int begin = copied_columns_.first, end = copied_columns_.second;
  for (int c = 0; c < in_; ++c) {
    const float* plane = x.plane(band.sample, c);
    for (int tr = 0; tr < band.tile_rows; ++tr) {
      const int ty = band.first_tile_row + tr;
      float* rows = work.rows.data();
      for (int a = 0; a < kInputTile; ++a) {
        float* row = rows + a * row_stride;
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
      float* out = work.transformed.data() + Eigen::Index(c) * tiles + Eigen::Index(tr) * tiles_w_;
      for (int g = 0; g < groups; ++g) {
        input_tiles(rows + g * kGroup * kTile, row_stride, std::min(kGroup, tiles_w_ - g * kGroup),
                    out + g * kGroup, stride);
      }
    }
  }
}

void Winograd3x3::output_transform(const Band& band, Workspace& work, Tensor& y) const {
  const Eigen::Index tiles = Eigen::Index(band.tile_rows) * tiles_w_;
  const Eigen::Index stride = point_stride(out_, tiles);
  // Groups of 16 tiles; the last reads past its tile row (the buffer has the slack) and its
  // extra columns are not stored.
  const int groups = (tiles_w_ + kGroup - 1) / kGroup;
  const int line_w = groups * kGroup * kTile;
  float* lines = work.lines.data();  // 4 × line_w
  for (int o = 0; o < out_; ++o) {
    for (int tr = 0; tr < band.tile_rows; ++tr) {
      const float* products =
          work.products.data() + Eigen::Index(o) * tiles + Eigen::Index(tr) * tiles_w_;
      for (int g = 0; g < groups; ++g)
        output_tiles(products + g * kGroup, stride, lines + g * kGroup * kTile, line_w);
      store_lines(band, tr, o, lines, line_w, y);
    }
  }
}

std::vector<Winograd3x3::StoreRun> Winograd3x3::store_runs(const WinogradPlan& plan) {
  std::vector<StoreRun> runs;
  for (bool accumulate : {false, true}) {
    for (int j = 0; j < plan.out_w; ++j) {
      const int d = plan.destination[size_t(j)];
      if (d < 0 || bool(plan.accumulate[size_t(j)]) != accumulate) continue;
      if (!runs.empty() && runs.back().accumulate == accumulate &&
          runs.back().from + runs.back().length == j && runs.back().to + runs.back().length == d) {
        ++runs.back().length;
      } else {
        runs.push_back({j, d, 1, accumulate});
      }
    }
  }
  return runs;
}

void Winograd3x3::store_lines(const Band& band, int tile_row, int o, const float* lines, int line_w,
                              Tensor& y) const {
  const WinogradPlan& plan = *plan_;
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
    for (const StoreRun& run : store_runs_) {
      if (run.accumulate) {
        for (int j = 0; j < run.length; ++j) destination[run.to + j] += line[run.from + j];
      } else {
        std::memcpy(destination + run.to, line + run.from, sizeof(float) * size_t(run.length));
      }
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
  store_runs_ = store_runs(plan);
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
    grow(work.rows, kInputTile * size_t(input_row_stride(tiles_w_)));
    grow(work.transformed, kPoints * size_t(point_stride(in_, Eigen::Index(band_tiles))));
    grow(work.products, kPoints * size_t(point_stride(out_, Eigen::Index(band_tiles))) + kGroup);
    grow(work.lines, kTile * size_t((tiles_w_ + kGroup - 1) / kGroup * kGroup) * kTile);
    const Eigen::Index tiles = Eigen::Index(band.tile_rows) * tiles_w_;
    if (precision_ == Precision::bf16 &&
        work.packed_transformed.size() < bf16::packed_right_words(in_, int(band_tiles)))
      work.packed_transformed.resize(bf16::packed_right_words(in_, int(band_tiles)));
    input_transform(x, band, work);
    channel_sums(tiles, work);
    output_transform(band, work, y);
  }
}

}  // namespace meshinv::nn
