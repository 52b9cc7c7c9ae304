#include "core/evaluation/frechet_distance.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>

#include "geometry/error.h"

namespace meshinv::evaluation {

namespace {

void check_features(const Eigen::MatrixXd& features) {
  if (features.rows() < 2) {
    throw Error("feature statistics need at least 2 samples, got " +
                std::to_string(features.rows()));
  }
  if (!features.allFinite()) throw Error("feature statistics: the features hold non-finite values");
}

void check_dimensions(Eigen::Index first, Eigen::Index second) {
  if (first != second) {
    throw Error("Fréchet distance: feature dimensions differ (" + std::to_string(first) + " and " +
                std::to_string(second) + ")");
  }
}

// Σ_i √max(λ_i, 0) over the eigenvalues of the symmetric `matrix` (its upper and lower triangles
// averaged first: rounding leaves products like √Σ1·Σ2·√Σ1 slightly asymmetric).
double trace_of_root(const Eigen::MatrixXd& matrix) {
  const Eigen::MatrixXd symmetric = 0.5 * (matrix + matrix.transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(symmetric, Eigen::EigenvaluesOnly);
  return solver.eigenvalues().cwiseMax(0.0).cwiseSqrt().sum();
}

// A = (X − μ)/√(N − 1), so that Σ = AᵀA.
Eigen::MatrixXd scaled_deviations(const Eigen::MatrixXd& features, Eigen::VectorXd& mean) {
  mean = features.colwise().mean().transpose();
  return (features.rowwise() - mean.transpose()) / std::sqrt(double(features.rows() - 1));
}

}  // namespace

FeatureStatistics feature_statistics(const Eigen::MatrixXd& features) {
  check_features(features);
  FeatureStatistics s;
  s.samples = int(features.rows());
  const Eigen::MatrixXd a = scaled_deviations(features, s.mean);
  s.covariance = a.transpose() * a;
  return s;
}

double frechet_distance(const FeatureStatistics& first, const FeatureStatistics& second) {
  const Eigen::Index d = first.mean.size();
  check_dimensions(d, second.mean.size());
  check_dimensions(d, first.covariance.rows());
  check_dimensions(d, second.covariance.rows());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> first_eigen(first.covariance);
  const Eigen::VectorXd root_values = first_eigen.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  const Eigen::MatrixXd root_first = first_eigen.eigenvectors() * root_values.asDiagonal() *
                                     first_eigen.eigenvectors().transpose();
  const double trace_root = trace_of_root(root_first * second.covariance * root_first);
  const double distance = (first.mean - second.mean).squaredNorm() + first.covariance.trace() +
                          second.covariance.trace() - 2.0 * trace_root;
  return std::max(distance, 0.0);
}

double frechet_distance(const Eigen::MatrixXd& first, const Eigen::MatrixXd& second) {
  check_features(first);
  check_features(second);
  check_dimensions(first.cols(), second.cols());
  if (std::min(first.rows(), second.rows()) >= first.cols()) {
    return frechet_distance(feature_statistics(first), feature_statistics(second));
  }
  Eigen::VectorXd first_mean, second_mean;
  const Eigen::MatrixXd a1 = scaled_deviations(first, first_mean);
  const Eigen::MatrixXd a2 = scaled_deviations(second, second_mean);
  const Eigen::MatrixXd k = a1 * a2.transpose();
  const double trace_root =
      k.rows() <= k.cols() ? trace_of_root(k * k.transpose()) : trace_of_root(k.transpose() * k);
  const double distance = (first_mean - second_mean).squaredNorm() + a1.squaredNorm() +
                          a2.squaredNorm() - 2.0 * trace_root;
  return std::max(distance, 0.0);
}

}  // namespace meshinv::evaluation
