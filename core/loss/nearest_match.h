#pragma once
// Nearest matches between two point sets under the Chamfer costs of method-reference §5, by a
// tiled, vectorised, multithreaded min-reduction with argmin: the #rows by #columns cost matrix is
// never stored (at 8192 × 8192 in double it would be 0.5 GB). Everything is in double, as the
// reference's distChamfer_raw is, so the argmin agrees with it up to exact ties.
// - Low-dimensional sets (positions only, or positions with 3 attributes: colours) sweep column
//   blocks with 8-lane vectors (GCC vector extensions: one AVX-512 register where available),
//   four rows at a time.
// - Other attribute counts (features) form |a|² + |b|² − 2 a·b, as the reference does, from dot
//   products accumulated in registers (4 rows × 16 columns) over column chunks that stay in
//   cache; the costs and minima are taken on the accumulators, so no tile is stored either.
// Rows are split over threads in contiguous ranges (static), column minima are merged in thread
// order: the result is the first index attaining the minimum, for any thread count.
#include <Eigen/Core>
#include <algorithm>
#include <vector>

namespace meshinv::loss {

// For each point of one set: the smallest cost to the other set and the first index attaining it.
struct Matches {
  std::vector<double> cost;
  std::vector<int> index;
};

// The Chamfer texture cost (method-reference §5.2):
// cost(i, j) = w_xy(|p_i − q_j|²)·(|a_i − b_j|² + attribute_offset), with the spatial weight
// w_xy(d) = max(spatial_offset + spatial_slope·d, 1).
struct WeightedCost {
  double spatial_offset = 0, spatial_slope = 0, attribute_offset = 0;
  double spatial_weight(double squared_distance) const {
    return std::max(spatial_offset + spatial_slope * squared_distance, 1.0);
  }
};

// Keeps per-thread buffers between calls (the inversion matches 700 times per photo).
class NearestMatcher {
 public:
  explicit NearestMatcher(int threads = 0) : threads_(threads) {}

  // cost(i, j) = |p_i − q_j|² between `row_positions` (#R by 2) and `column_positions`
  // (#C by 2). Either output may be null (that direction is not needed).
  void match_squared(const Eigen::MatrixX2d& row_positions,
                     const Eigen::MatrixX2d& column_positions, Matches* row_matches,
                     Matches* column_matches);

  // WeightedCost between rows (positions #R by 2, attributes #R by D) and columns (#C by 2,
  // #C by D). Either output may be null.
  void match_weighted(const Eigen::MatrixX2d& row_positions, const Eigen::MatrixXd& row_attributes,
                      const Eigen::MatrixX2d& column_positions,
                      const Eigen::MatrixXd& column_attributes, const WeightedCost& cost,
                      Matches* row_matches, Matches* column_matches);

 private:
  template <int D, bool Weighted>
  void sweep_lanes(const Eigen::MatrixX2d& row_positions, const Eigen::MatrixXd* row_attributes,
                   const Eigen::MatrixX2d& column_positions,
                   const Eigen::MatrixXd* column_attributes, const WeightedCost& cost,
                   Matches* row_matches, Matches* column_matches);
  void sweep_dot(const Eigen::MatrixX2d& row_positions, const Eigen::MatrixXd& row_attributes,
                 const Eigen::MatrixX2d& column_positions, const Eigen::MatrixXd& column_attributes,
                 const WeightedCost& cost, Matches* row_matches, Matches* column_matches);
  int thread_count() const;
  void merge_columns(int threads, int columns, Matches& column_matches) const;

  int threads_;
  std::vector<double> rows_, columns_;  // padded structure-of-arrays copies
  // Per thread: column minima and their row indices over that thread's rows.
  std::vector<std::vector<double>> thread_column_cost_;
  std::vector<std::vector<double>> thread_column_index_;
  std::vector<double> row_norms_, column_norms_;  // |a|², |b|² of the padded copies
  std::vector<double> row_cost_;                  // running row minima over column chunks
  std::vector<int> row_index_;
};

}  // namespace meshinv::loss
