#pragma once
// Symmetric Chamfer-L2 and F-score@τ between two triangle surfaces A (the reconstruction) and B
// (the ground truth), both in one frame (for meshinv: the unit-radius canonical frame, where the
// asset's half-length is 1). With a_i ~ uniform on A and b_j ~ uniform on B (area-weighted,
// seeded, surface_samples.h) and d(·, S) the point-to-surface distance (surface_distance.h):
//   Chamfer-L2 = mean_i d(a_i, B)² + mean_j d(b_j, A)²
//   precision@τ = fraction of a_i with d(a_i, B) < τ   (how much of A lies on B)
//   recall@τ    = fraction of b_j with d(b_j, A) < τ   (how much of B A covers)
//   F@τ = 2·P·R / (P + R)   (0 when both are 0)
#include <cstdint>
#include <vector>

#include "geometry/mesh_arrays.h"

namespace meshinv::metrics {

// τ of the default F-scores, in units of the canonical frame (issue 10).
inline const std::vector<double> kDefaultFscoreThresholds = {0.01, 0.02, 0.05};
inline constexpr int kDefaultSurfaceSamples = 10000;

struct FscoreAt {
  double threshold = 0, precision = 0, recall = 0, fscore = 0;
};

struct SurfaceComparison {
  double chamfer_l2 = 0;
  double a_to_b = 0, b_to_a = 0;  // the two mean squared distances of chamfer_l2
  std::vector<FscoreAt> fscores;  // one per threshold, in the order given
};

struct SurfaceComparisonOptions {
  int samples = kDefaultSurfaceSamples;  // per surface
  std::uint64_t seed = 0;                // B's samples use seed + 1
  std::vector<double> thresholds = kDefaultFscoreThresholds;
};

// From the distances alone (squared, per sample of A to B and of B to A).
SurfaceComparison compare_surface_distances(const Eigen::VectorXd& a_to_b_squared,
                                            const Eigen::VectorXd& b_to_a_squared,
                                            const std::vector<double>& thresholds);

// Throws meshinv::Error for a surface of zero area, no face, or a threshold ≤ 0.
SurfaceComparison compare_surfaces(const MatrixX3fR& a_vertices, const MatrixX3iR& a_faces,
                                   const MatrixX3fR& b_vertices, const MatrixX3iR& b_faces,
                                   const SurfaceComparisonOptions& options = {});

}  // namespace meshinv::metrics
