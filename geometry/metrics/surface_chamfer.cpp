#include "geometry/metrics/surface_chamfer.h"

#include "geometry/error.h"
#include "geometry/metrics/surface_distance.h"
#include "geometry/metrics/surface_samples.h"

namespace meshinv::metrics {
namespace {

double fraction_within(const Eigen::VectorXd& squared, double threshold) {
  if (squared.size() == 0) return 0;
  return double((squared.array() < threshold * threshold).count()) / double(squared.size());
}

}  // namespace

SurfaceComparison compare_surface_distances(const Eigen::VectorXd& a_to_b_squared,
                                            const Eigen::VectorXd& b_to_a_squared,
                                            const std::vector<double>& thresholds) {
  SurfaceComparison result;
  result.a_to_b = a_to_b_squared.size() > 0 ? a_to_b_squared.mean() : 0;
  result.b_to_a = b_to_a_squared.size() > 0 ? b_to_a_squared.mean() : 0;
  result.chamfer_l2 = result.a_to_b + result.b_to_a;
  for (const double threshold : thresholds) {
    if (!(threshold > 0)) throw Error("an F-score threshold must be > 0");
    FscoreAt f;
    f.threshold = threshold;
    f.precision = fraction_within(a_to_b_squared, threshold);
    f.recall = fraction_within(b_to_a_squared, threshold);
    const double sum = f.precision + f.recall;
    f.fscore = sum > 0 ? 2 * f.precision * f.recall / sum : 0;
    result.fscores.push_back(f);
  }
  return result;
}

SurfaceComparison compare_surfaces(const MatrixX3fR& a_vertices, const MatrixX3iR& a_faces,
                                   const MatrixX3fR& b_vertices, const MatrixX3iR& b_faces,
                                   const SurfaceComparisonOptions& options) {
  const Eigen::MatrixX3d a_samples =
      sample_surface(a_vertices, a_faces, options.samples, options.seed);
  const Eigen::MatrixX3d b_samples =
      sample_surface(b_vertices, b_faces, options.samples, options.seed + 1);
  const SurfaceDistance to_a(a_vertices, a_faces), to_b(b_vertices, b_faces);
  return compare_surface_distances(to_b.squared_distances(a_samples),
                                   to_a.squared_distances(b_samples), options.thresholds);
}

}  // namespace meshinv::metrics
