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

void NearestMatcher::sweep_dot(const Eigen::MatrixX2d& row_positions,
                               const Eigen::MatrixXd& row_attributes,
                               const Eigen::MatrixX2d& column_positions,
                               const Eigen::MatrixXd& column_attributes, const WeightedCost& cost,
                               Matches* row_matches, Matches* column_matches) {
  // Columns in chunks that stay in L2 while every row block of a thread sweeps them; per row
  // block, 4 rows × 16 columns of dot products in 8 vector accumulators.
  constexpr int kChunk = 256, kColumnStep = 2 * kLanes;
  const int d = int(row_attributes.cols());
  const int n_rows = int(row_positions.rows()), n_columns = int(column_positions.rows());
  const int row_length = padded(n_rows, kRowBlock), column_length = padded(n_columns, kChunk);
  to_padded_soa(row_positions, &row_attributes, d, row_length, rows_);
  to_padded_soa(column_positions, &column_attributes, d, column_length, columns_);
  row_norms_.assign(size_t(row_length), 0.0);
  column_norms_.assign(size_t(column_length), 0.0);
  for (int c = 0; c < d; ++c) {
    const double* a = rows_.data() + size_t(2 + c) * row_length;
    for (int i = 0; i < row_length; ++i) row_norms_[size_t(i)] += a[i] * a[i];
    const double* b = columns_.data() + size_t(2 + c) * column_length;
    for (int j = 0; j < column_length; ++j) column_norms_[size_t(j)] += b[j] * b[j];
  }
  row_cost_.assign(size_t(row_length), kInfinity);
  row_index_.assign(size_t(row_length), 0);
  const int blocks = row_length / kRowBlock;
  const int threads = std::max(1, std::min(thread_count(), blocks));
  if (column_matches) {
    thread_column_cost_.resize(size_t(threads));
    thread_column_index_.resize(size_t(threads));
  }
  const double* rows = rows_.data();
  const double* columns = columns_.data();
  const Vec lane_index = {0, 1, 2, 3, 4, 5, 6, 7};
  const Vec one = splat(1.0), two = splat(2.0), spatial_offset = splat(cost.spatial_offset),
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
    for (int j0 = 0; j0 < column_length; j0 += kChunk) {
      for (int block = first; block < last; ++block) {
        const int i0 = block * kRowBlock;
        Vec best[kRowBlock], best_index[kRowBlock];
        for (int r = 0; r < kRowBlock; ++r) {
          best[r] = splat(kInfinity);
          best_index[r] = splat(0.0);
        }
        for (int j = j0; j < j0 + kChunk; j += kColumnStep) {
          Vec dot[kRowBlock][2] = {};
          for (int c = 0; c < d; ++c) {
            const double* b = columns + size_t(2 + c) * column_length + j;
            const Vec b0 = load(b), b1 = load(b + kLanes);
            const double* a = rows + size_t(2 + c) * row_length + i0;
            for (int r = 0; r < kRowBlock; ++r) {
              const Vec ar = splat(a[r]);
              dot[r][0] += ar * b0;
              dot[r][1] += ar * b1;
            }
          }
          for (int h = 0; h < 2; ++h) {
            const int jh = j + h * kLanes;
            const Vec qx = load(columns + jh), qy = load(columns + column_length + jh);
            const Vec qn = load(column_norms_.data() + jh);
            const Vec j_index = lane_index + double(jh);
            Vec block_min = splat(kInfinity), block_index = splat(0.0);
            for (int r = 0; r < kRowBlock; ++r) {
              const Vec dx = splat(rows[i0 + r]) - qx, dy = splat(rows[row_length + i0 + r]) - qy;
              Vec w = spatial_offset + spatial_slope * (dx * dx + dy * dy);
              w = w > one ? w : one;
              // |a|² + |b|² − 2 a·b, as the reference forms it.
              const Vec da = splat(row_norms_[size_t(i0 + r)]) + qn - two * dot[r][h];
              const Vec value = w * (da + attribute_offset);
              const auto better = value < best[r];
              best[r] = better ? value : best[r];
              best_index[r] = better ? j_index : best_index[r];
              const auto lower = value < block_min;
              block_min = lower ? value : block_min;
              block_index = lower ? splat(double(i0 + r)) : block_index;
            }
            if (column_matches) {
              const Vec held = load(column_cost + jh), held_index = load(column_index + jh);
              const auto lower = block_min < held;
              store(column_cost + jh, lower ? block_min : held);
              store(column_index + jh, lower ? block_index : held_index);
            }
          }
        }
        // Chunks arrive in column order: a strictly smaller cost keeps the first index.
        for (int r = 0; r < kRowBlock; ++r) {
          double chunk_cost;
          int chunk_index;
          reduce_lanes(best[r], best_index[r], chunk_cost, chunk_index);
          if (chunk_cost < row_cost_[size_t(i0 + r)]) {
            row_cost_[size_t(i0 + r)] = chunk_cost;
            row_index_[size_t(i0 + r)] = chunk_index;
          }
        }
      }
    }
  }
  if (row_matches) {
    row_matches->cost.assign(row_cost_.begin(), row_cost_.begin() + n_rows);
    row_matches->index.assign(row_index_.begin(), row_index_.begin() + n_rows);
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
    sweep_dot(row_positions, row_attributes, column_positions, column_attributes, cost, row_matches,
              column_matches);
  }
}

}  // namespace meshinv::loss
