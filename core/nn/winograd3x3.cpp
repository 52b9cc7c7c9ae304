#include "core/nn/winograd3x3.h"

#include <omp.h>

#include <algorithm>
#include <cstring>

#include "geometry/error.h"

namespace meshinv::nn {
namespace {

constexpr int kTile = 4;                 // outputs per tile side: F(4×4, 3×3)
constexpr int kInputTile = kTile + 2;    // inputs per tile side
constexpr int kPoints = kInputTile * kInputTile;  // transformed positions, one GEMM each
// Tiles per band: enough columns for an efficient GEMM (U_k is out × in, up to 256 × 256), few
// enough that a band's transformed input and products stay within a few MiB (bench:
// generator_bench BM_Conv, docs/performance.md).
constexpr int kTilesPerBand = 128;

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

// Bᵀ d for six values at `d` with stride s, written to six outputs with stride t.
inline void input_1d(const float* d, int s, float* v, int t) {
  const float d0 = d[0], d1 = d[s], d2 = d[2 * s], d3 = d[3 * s], d4 = d[4 * s], d5 = d[5 * s];
  v[0] = 4.0f * d0 - 5.0f * d2 + d4;
  v[t] = (d3 + d4) - 4.0f * (d1 + d2);
  v[2 * t] = (d4 - d3) + 4.0f * (d1 - d2);
  v[3 * t] = (d4 - d2) + 2.0f * (d3 - d1);
  v[4 * t] = (d4 - d2) - 2.0f * (d3 - d1);
  v[5 * t] = 4.0f * d1 - 5.0f * d3 + d5;
}

}  // namespace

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
  const Eigen::Index tiles = Eigen::Index(band.tile_rows) * tiles_w_;
  const Eigen::Index point_stride = Eigen::Index(in_) * tiles;
  // The run of columns that read consecutive x columns: copied as one block.
  const int* columns = tile_columns_source_.data();
  int begin = 0;
  while (begin < padded_w && columns[begin] < 0) ++begin;
  int end = begin + 1;
  while (end < padded_w && columns[end] == columns[end - 1] + 1) ++end;
  end = std::min(end, padded_w);
  for (int c = 0; c < in_; ++c) {
    const float* plane = x.plane(band.sample, c);
    for (int tr = 0; tr < band.tile_rows; ++tr) {
      const int ty = band.first_tile_row + tr;
      float* rows = work.rows.data();
      for (int a = 0; a < kInputTile; ++a) {
        float* row = rows + a * padded_w;
        const int source = tile_rows_source_[size_t(ty * kTile + a)];
        if (source < 0) {
          std::fill(row, row + padded_w, 0.0f);
          continue;
        }
        const float* in = plane + Eigen::Index(source) * x.w();
        for (int j = 0; j < begin; ++j) row[j] = columns[j] >= 0 ? in[columns[j]] : 0.0f;
        if (end > begin) std::memcpy(row + begin, in + columns[begin], sizeof(float) * (end - begin));
        for (int j = std::max(begin, end); j < padded_w; ++j)
          row[j] = columns[j] >= 0 ? in[columns[j]] : 0.0f;
      }
      // Bᵀ along the rows, all columns at once (contiguous, vectorised).
      float* rt = work.row_transform.data();
      for (int j = 0; j < padded_w; ++j) input_1d(rows + j, padded_w, rt + j, padded_w);
      // B along the columns, per tile; the tiles of a row overlap by two columns.
      float* out = work.transformed.data() + Eigen::Index(c) * tiles + Eigen::Index(tr) * tiles_w_;
      for (int k1 = 0; k1 < kInputTile; ++k1) {
        const float* line = rt + k1 * padded_w;
        float* d = work.deinterleaved.data();
        for (int e = 0; e < kInputTile; ++e) {
          for (int t = 0; t < tiles_w_; ++t) d[e * tiles_w_ + t] = line[t * kTile + e];
        }
        float* v = out + Eigen::Index(k1 * kInputTile) * point_stride;
        for (int t = 0; t < tiles_w_; ++t)
          input_1d(d + t, tiles_w_, v + t, int(point_stride));
      }
    }
  }
}

void Winograd3x3::output_transform(const Band& band, Workspace& work, Tensor& y) const {
  const WinogradPlan& plan = *plan_;
  const int line_w = tiles_w_ * kTile;
  const Eigen::Index tiles = Eigen::Index(band.tile_rows) * tiles_w_;
  const Eigen::Index point_stride = Eigen::Index(out_) * tiles;
  bool identity = true;
  for (int j = 0; j < plan.out_w && identity; ++j)
    identity = plan.destination[size_t(j)] == j && !plan.accumulate[size_t(j)];
  float* z = work.deinterleaved.data();  // 6 × 4 × tiles_w: Aᵀ along the second index
  float* lines = work.lines.data();      // 4 × line_w
  for (int o = 0; o < out_; ++o) {
    for (int tr = 0; tr < band.tile_rows; ++tr) {
      const float* m = work.products.data() + Eigen::Index(o) * tiles + Eigen::Index(tr) * tiles_w_;
      for (int k1 = 0; k1 < kInputTile; ++k1) {
        const float* p = m + Eigen::Index(k1 * kInputTile) * point_stride;
        float* zk = z + k1 * kTile * tiles_w_;
        for (int t = 0; t < tiles_w_; ++t) {
          const float m0 = p[t], m1 = p[point_stride + t], m2 = p[2 * point_stride + t],
                      m3 = p[3 * point_stride + t], m4 = p[4 * point_stride + t],
                      m5 = p[5 * point_stride + t];
          zk[t] = m0 + m1 + m2 + m3 + m4;
          zk[tiles_w_ + t] = (m1 - m2) + 2.0f * (m3 - m4);
          zk[2 * tiles_w_ + t] = (m1 + m2) + 4.0f * (m3 + m4);
          zk[3 * tiles_w_ + t] = (m1 - m2) + 8.0f * (m3 - m4) + m5;
        }
      }
      const int zs = kTile * tiles_w_;  // stride between k1 in z
      for (int s = 0; s < kTile; ++s) {
        const float* zc = z + s * tiles_w_;
        for (int t = 0; t < tiles_w_; ++t) {
          const float m0 = zc[t], m1 = zc[zs + t], m2 = zc[2 * zs + t], m3 = zc[3 * zs + t],
                      m4 = zc[4 * zs + t], m5 = zc[5 * zs + t];
          const int j = t * kTile + s;
          lines[j] = m0 + m1 + m2 + m3 + m4;
          lines[line_w + j] = (m1 - m2) + 2.0f * (m3 - m4);
          lines[2 * line_w + j] = (m1 + m2) + 4.0f * (m3 + m4);
          lines[3 * line_w + j] = (m1 - m2) + 8.0f * (m3 - m4) + m5;
        }
      }
      for (int r = 0; r < kTile; ++r) {
        const int i = (band.first_tile_row + tr) * kTile + r;
        if (i >= plan.out_h) break;
        const float* line = lines + r * line_w;
        float* destination = y.plane(band.sample, o) + Eigen::Index(i) * y.w();
        if (identity) {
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
  }
}

void Winograd3x3::correlate(const Tensor& x, const WinogradPlan& plan, Tensor& y) {
  if (x.c() != in_ || y.c() != out_ || y.n() != x.n() || y.h() != plan.out_h) {
    throw Error("winograd: input " + x.shape().to_string() + " and output " +
                y.shape().to_string() + " do not fit the kernel (" + std::to_string(out_) + " × " +
                std::to_string(in_) + ") and plan");
  }
  plan_ = &plan;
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
  workspaces_.resize(size_t(threads));
  const size_t band_tiles = size_t(tile_rows) * tiles_w_;
  const size_t padded_w = size_t(tiles_w_) * kTile + 2;
  for (Workspace& work : workspaces_) {
    work.rows.resize(kInputTile * padded_w);
    work.row_transform.resize(kInputTile * padded_w);
    work.deinterleaved.resize(kInputTile * std::max<size_t>(kTile, kInputTile) * tiles_w_);
    work.transformed.resize(kPoints * size_t(in_) * band_tiles);
    work.products.resize(kPoints * size_t(out_) * band_tiles);
    work.lines.resize(kTile * size_t(tiles_w_) * kTile);
  }
  const size_t matrix = size_t(out_) * in_;
#pragma omp parallel for schedule(dynamic) if (bands_.size() > 1)
  for (size_t j = 0; j < bands_.size(); ++j) {
    const Band& band = bands_[j];
    Workspace& work = workspaces_[size_t(omp_get_thread_num())];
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
