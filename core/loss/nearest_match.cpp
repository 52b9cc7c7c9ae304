#include "core/loss/nearest_match.h"

#include <omp.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "geometry/error.h"

namespace meshinv::loss {

namespace {

constexpr int kLanes = 8;     // doubles per vector: one AVX-512 register
constexpr int kRowBlock = 4;  // rows sharing each column vector load
// Padding points sit this far away: their costs (≥ 1e200) never win and stay finite.
constexpr double kFarAway = 1e100;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

using Vec = double __attribute__((vector_size(kLanes * sizeof(double))));

inline Vec load(const double* p) {
  Vec v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store(double* p, Vec v) { std::memcpy(p, &v, sizeof v); }
inline Vec splat(double x) { return Vec{} + x; }

int padded(int n, int multiple) { return (n + multiple - 1) / multiple * multiple; }

// Copies positions and attributes into `soa` as 2 + D arrays of `length` (≥ n) doubles each,
// padding with far-away points.
void to_padded_soa(const Eigen::MatrixX2d& positions, const Eigen::MatrixXd* attributes, int d,
                   int length, std::vector<double>& soa) {
  const int n = int(positions.rows());
  soa.assign(size_t(2 + d) * size_t(length), 0.0);
  for (int k = 0; k < 2; ++k) {
    std::copy_n(positions.col(k).data(), n, soa.data() + size_t(k) * length);
    std::fill(soa.begin() + size_t(k) * length + n, soa.begin() + size_t(k + 1) * length, kFarAway);
  }
  for (int c = 0; c < d; ++c) {
    std::copy_n(attributes->col(c).data(), n, soa.data() + size_t(2 + c) * length);
  }
}

void check_finite(const Eigen::MatrixX2d& positions, const Eigen::MatrixXd* attributes,
                  const char* which) {
  if (!positions.allFinite() || (attributes && !attributes->allFinite())) {
    throw Error(std::string("Chamfer matching: the ") + which +
                " point set has a non-finite position or attribute");
  }
}

// Smallest of 8 lanes, first index on ties.
inline void reduce_lanes(Vec cost, Vec index, double& best_cost, int& best_index) {
  best_cost = cost[0];
  double best = index[0];
  for (int l = 1; l < kLanes; ++l) {
    if (cost[l] < best_cost || (cost[l] == best_cost && index[l] < best)) {
      best_cost = cost[l];
      best = index[l];
    }
  }
  best_index = int(best);
}

}  // namespace

int NearestMatcher::thread_count() const { return threads_ > 0 ? threads_ : omp_get_max_threads(); }

void NearestMatcher::merge_columns(int threads, int columns, Matches& column_matches) const {
  column_matches.cost.assign(size_t(columns), kInfinity);
  column_matches.index.assign(size_t(columns), 0);
  for (int t = 0; t < threads; ++t) {
    const double* cost = thread_column_cost_[size_t(t)].data();
    const double* index = thread_column_index_[size_t(t)].data();
    for (int j = 0; j < columns; ++j) {
      if (cost[j] < column_matches.cost[size_t(j)]) {
        column_matches.cost[size_t(j)] = cost[j];
        column_matches.index[size_t(j)] = int(index[j]);
      }
    }
  }
}

template <int D, bool Weighted>
void NearestMatcher::sweep_lanes(const Eigen::MatrixX2d& row_positions,
                                 const Eigen::MatrixXd* row_attributes,
                                 const Eigen::MatrixX2d& column_positions,
                                 const Eigen::MatrixXd* column_attributes, const WeightedCost& cost,
                                 Matches* row_matches, Matches* column_matches) {
  const int n_rows = int(row_positions.rows()), n_columns = int(column_positions.rows());
  const int row_length = padded(n_rows, kRowBlock), column_length = padded(n_columns, kLanes);
  to_padded_soa(row_positions, row_attributes, D, row_length, rows_);
  to_padded_soa(column_positions, column_attributes, D, column_length, columns_);
  if (row_matches) {
    row_matches->cost.resize(size_t(n_rows));
    row_matches->index.resize(size_t(n_rows));
  }
  const int threads = std::max(1, std::min(thread_count(), row_length / kRowBlock));
  if (column_matches) {
    thread_column_cost_.resize(size_t(threads));
    thread_column_index_.resize(size_t(threads));
  }
  const int blocks = row_length / kRowBlock;
  const double* rows = rows_.data();
  const double* columns = columns_.data();
  const Vec lane_index = {0, 1, 2, 3, 4, 5, 6, 7};
  const Vec one = splat(1.0), spatial_offset = splat(cost.spatial_offset),
            spatial_slope = splat(cost.spatial_slope),
            attribute_offset = splat(cost.attribute_offset);

#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    const int first = int(int64_t(blocks) * t / threads);
    const int last = int(int64_t(blocks) * (t + 1) / threads);
    double* column_cost = nullptr;
    double* column_index = nullptr;
    if (column_matches) {
      thread_column_cost_[size_t(t)].assign(size_t(column_length), kInfinity);
      thread_column_index_[size_t(t)].assign(size_t(column_length), 0.0);
      column_cost = thread_column_cost_[size_t(t)].data();
      column_index = thread_column_index_[size_t(t)].data();
    }
    for (int block = first; block < last; ++block) {
      const int i0 = block * kRowBlock;
      Vec px[kRowBlock], py[kRowBlock], pa[kRowBlock][D > 0 ? D : 1];
      Vec best[kRowBlock], best_index[kRowBlock];
      for (int r = 0; r < kRowBlock; ++r) {
        px[r] = splat(rows[i0 + r]);
        py[r] = splat(rows[row_length + i0 + r]);
        for (int c = 0; c < D; ++c) pa[r][c] = splat(rows[size_t(2 + c) * row_length + i0 + r]);
        best[r] = splat(kInfinity);
        best_index[r] = splat(0.0);
      }
      for (int j = 0; j < column_length; j += kLanes) {
        const Vec qx = load(columns + j), qy = load(columns + column_length + j);
        Vec qa[D > 0 ? D : 1];
        for (int c = 0; c < D; ++c) qa[c] = load(columns + size_t(2 + c) * column_length + j);
        const Vec j_index = lane_index + double(j);
        Vec block_min = splat(kInfinity), block_index = splat(0.0);
#pragma GCC unroll 4
        for (int r = 0; r < kRowBlock; ++r) {
          const Vec dx = px[r] - qx, dy = py[r] - qy;
          Vec d = dx * dx + dy * dy;
          if constexpr (Weighted) {
            Vec w = spatial_offset + spatial_slope * d;
            w = w > one ? w : one;
            Vec da = attribute_offset;
            for (int c = 0; c < D; ++c) {
              const Vec t_c = pa[r][c] - qa[c];
              da += t_c * t_c;
            }
            d = w * da;
          }
          const auto better = d < best[r];
          best[r] = better ? d : best[r];
          best_index[r] = better ? j_index : best_index[r];
          if (column_matches) {
            const auto lower = d < block_min;
            block_min = lower ? d : block_min;
            block_index = lower ? splat(double(i0 + r)) : block_index;
          }
        }
        if (column_matches) {
          const Vec held = load(column_cost + j), held_index = load(column_index + j);
          const auto lower = block_min < held;
          store(column_cost + j, lower ? block_min : held);
          store(column_index + j, lower ? block_index : held_index);
        }
      }
      if (row_matches) {
        for (int r = 0; r < kRowBlock && i0 + r < n_rows; ++r) {
          reduce_lanes(best[r], best_index[r], row_matches->cost[size_t(i0 + r)],
                       row_matches->index[size_t(i0 + r)]);
        }
      }
    }
  }
  if (column_matches) merge_columns(threads, n_columns, *column_matches);
}

void NearestMatcher::sweep_gemm(const Eigen::MatrixX2d& row_positions,
                                const Eigen::MatrixXd& row_attributes,
                                const Eigen::MatrixX2d& column_positions,
                                const Eigen::MatrixXd& column_attributes, const WeightedCost& cost,
                                Matches* row_matches, Matches* column_matches) {
  // Tiles: 64 rows × 256 columns of the cost matrix (128 KiB) per thread.
  constexpr int kTileRows = 64, kTileColumns = 256;
  const int n_rows = int(row_positions.rows()), n_columns = int(column_positions.rows());
  const Eigen::VectorXd row_norms = row_attributes.rowwise().squaredNorm();
  const Eigen::VectorXd column_norms = column_attributes.rowwise().squaredNorm();
  if (row_matches) {
    row_matches->cost.assign(size_t(n_rows), kInfinity);
    row_matches->index.assign(size_t(n_rows), 0);
  }
  const int row_tiles = (n_rows + kTileRows - 1) / kTileRows;
  const int threads = std::max(1, std::min(thread_count(), row_tiles));
  thread_tiles_.resize(size_t(threads));
  if (column_matches) {
    thread_column_cost_.resize(size_t(threads));
    thread_column_index_.resize(size_t(threads));
  }
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    const int first = int(int64_t(row_tiles) * t / threads);
    const int last = int(int64_t(row_tiles) * (t + 1) / threads);
    Eigen::MatrixXd& tile = thread_tiles_[size_t(t)];
    double* column_cost = nullptr;
    double* column_index = nullptr;
    if (column_matches) {
      thread_column_cost_[size_t(t)].assign(size_t(n_columns), kInfinity);
      thread_column_index_[size_t(t)].assign(size_t(n_columns), 0.0);
      column_cost = thread_column_cost_[size_t(t)].data();
      column_index = thread_column_index_[size_t(t)].data();
    }
    for (int row_tile = first; row_tile < last; ++row_tile) {
      const int i0 = row_tile * kTileRows, ni = std::min(kTileRows, n_rows - i0);
      for (int j0 = 0; j0 < n_columns; j0 += kTileColumns) {
        const int nj = std::min(kTileColumns, n_columns - j0);
        tile.resize(ni, nj);
        tile.noalias() =
            row_attributes.middleRows(i0, ni) * column_attributes.middleRows(j0, nj).transpose();
        for (int jj = 0; jj < nj; ++jj) {
          const int j = j0 + jj;
          const double qx = column_positions(j, 0), qy = column_positions(j, 1);
          double* g = tile.col(jj).data();
          // Turn the dot products into costs in place, then reduce.
          for (int ii = 0; ii < ni; ++ii) {
            const double dx = row_positions(i0 + ii, 0) - qx, dy = row_positions(i0 + ii, 1) - qy;
            const double da = row_norms[i0 + ii] + column_norms[j] - 2 * g[ii];
            g[ii] = cost.spatial_weight(dx * dx + dy * dy) * (da + cost.attribute_offset);
          }
          if (row_matches) {
            for (int ii = 0; ii < ni; ++ii) {
              if (g[ii] < row_matches->cost[size_t(i0 + ii)]) {
                row_matches->cost[size_t(i0 + ii)] = g[ii];
                row_matches->index[size_t(i0 + ii)] = j;
              }
            }
          }
          if (column_matches) {
            for (int ii = 0; ii < ni; ++ii) {
              if (g[ii] < column_cost[j]) {
                column_cost[j] = g[ii];
                column_index[j] = double(i0 + ii);
              }
            }
          }
        }
      }
    }
  }
  if (column_matches) merge_columns(threads, n_columns, *column_matches);
}

void NearestMatcher::match_squared(const Eigen::MatrixX2d& row_positions,
                                   const Eigen::MatrixX2d& column_positions, Matches* row_matches,
                                   Matches* column_matches) {
  check_finite(row_positions, nullptr, "first");
  check_finite(column_positions, nullptr, "second");
  if (row_positions.rows() == 0 || column_positions.rows() == 0) {
    throw Error("Chamfer matching: a point set is empty");
  }
  sweep_lanes<0, false>(row_positions, nullptr, column_positions, nullptr, WeightedCost(),
                        row_matches, column_matches);
}

void NearestMatcher::match_weighted(const Eigen::MatrixX2d& row_positions,
                                    const Eigen::MatrixXd& row_attributes,
                                    const Eigen::MatrixX2d& column_positions,
                                    const Eigen::MatrixXd& column_attributes,
                                    const WeightedCost& cost, Matches* row_matches,
                                    Matches* column_matches) {
  if (row_attributes.rows() != row_positions.rows() ||
      column_attributes.rows() != column_positions.rows() ||
      row_attributes.cols() != column_attributes.cols()) {
    throw Error("Chamfer matching: positions and attributes disagree in point or channel count (" +
                std::to_string(row_positions.rows()) + " and " +
                std::to_string(row_attributes.rows()) + " points, " +
                std::to_string(row_attributes.cols()) + " vs " +
                std::to_string(column_attributes.cols()) + " channels)");
  }
  check_finite(row_positions, &row_attributes, "first");
  check_finite(column_positions, &column_attributes, "second");
  if (row_positions.rows() == 0 || column_positions.rows() == 0) {
    throw Error("Chamfer matching: a point set is empty");
  }
  if (row_attributes.cols() == 3) {
    sweep_lanes<3, true>(row_positions, &row_attributes, column_positions, &column_attributes, cost,
                         row_matches, column_matches);
  } else {
    sweep_gemm(row_positions, row_attributes, column_positions, column_attributes, cost,
               row_matches, column_matches);
  }
}

}  // namespace meshinv::loss
