#pragma once
// The Fréchet distance between two Gaussians fitted to feature sets (FID, method-reference §8):
//   d² = ‖μ1 − μ2‖² + tr Σ1 + tr Σ2 − 2·tr √(Σ1·Σ2).
// The reference takes scipy.linalg.sqrtm of the non-symmetric product Σ1·Σ2 and drops a small
// imaginary part. Here the trace comes from symmetric eigendecompositions (Eigen's
// SelfAdjointEigenSolver), which stay real for positive semi-definite Σ:
//   √Σ1 = V·diag(√λ)·Vᵀ from Σ1 = V·diag(λ)·Vᵀ;
//   M = √Σ1·Σ2·√Σ1 is symmetric PSD with the eigenvalues of Σ1·Σ2, so
//   tr √(Σ1·Σ2) = Σ_i √λ_i(M).
// Rounding makes tiny negative eigenvalues; they are clamped to 0.
//
// With fewer samples than dimensions (12 pictures, 2048 features) the same eigenvalues come
// cheaper from the samples: with A_k = (X_k − μ_k)/√(N_k − 1) (N_k × d), Σ_k = A_kᵀA_k and
// M = (A2·√Σ1)ᵀ(A2·√Σ1), whose non-zero eigenvalues are those of A2·Σ1·A2ᵀ = KᵀK with
// K = A1·A2ᵀ (N1 × N2). So tr √(Σ1·Σ2) = Σ_i √λ_i(KᵀK) (or of K·Kᵀ, the smaller), an
// N × N problem instead of d × d (a 2048² eigendecomposition takes ~50 s here). The
// feature-set overload picks that form whenever a set has fewer samples than dimensions.
#include <Eigen/Core>

namespace meshinv::evaluation {

struct FeatureStatistics {
  Eigen::VectorXd mean;        // d
  Eigen::MatrixXd covariance;  // d × d, unbiased (N − 1), as numpy.cov(rowvar=False)
  int samples = 0;
};

// Mean and covariance of the rows of `features` (N × d, N ≥ 2). Throws meshinv::Error for fewer
// than 2 rows or a non-finite value.
FeatureStatistics feature_statistics(const Eigen::MatrixXd& features);

// d² above from the statistics (the d × d form), ≥ 0 (rounding clamped). Throws
// meshinv::Error when the dimensions differ.
double frechet_distance(const FeatureStatistics& first, const FeatureStatistics& second);

// d² between the Gaussians of two feature sets (rows are samples, N ≥ 2 each, the same d): the
// sample form when min(N1, N2) < d, else the statistics form. Throws meshinv::Error as above.
double frechet_distance(const Eigen::MatrixXd& first, const Eigen::MatrixXd& second);

}  // namespace meshinv::evaluation
