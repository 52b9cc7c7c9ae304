#include "core/evaluation/frechet_distance.h"

#include <doctest/doctest.h>

#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <random>

#include "geometry/error.h"

using namespace meshinv;
using namespace meshinv::evaluation;

namespace {

Eigen::MatrixXd random_features(int rows, int cols, double scale, double shift, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index k = 0; k < m.size(); ++k) m.data()[k] = normal(rng) * scale + shift;
  return m;
}

}  // namespace

TEST_CASE("unit: Fréchet distance of Gaussians with diagonal covariances is the closed form") {
  // d² = Σ (μ1 − μ2)² + Σ (√a − √b)² for diagonal Σ1 = diag(a), Σ2 = diag(b).
  FeatureStatistics first, second;
  first.mean = Eigen::Vector3d(0, 1, 2);
  second.mean = Eigen::Vector3d(1, 1, 0);
  first.covariance = Eigen::Vector3d(1, 4, 9).asDiagonal();
  second.covariance = Eigen::Vector3d(4, 4, 1).asDiagonal();
  const double expected = (1 + 0 + 4) + (1 + 0 + 4);
  CHECK(frechet_distance(first, second) == doctest::Approx(expected).epsilon(1e-12));
  CHECK(frechet_distance(second, first) == doctest::Approx(expected).epsilon(1e-12));
  CHECK(frechet_distance(first, first) == doctest::Approx(0.0).epsilon(1e-12));
}

TEST_CASE("unit: the sample form of the Fréchet distance equals the statistics form") {
  // Fewer samples than dimensions: rank-deficient covariances, the evaluation's case.
  const Eigen::MatrixXd a = random_features(9, 40, 1.0, 0.0, 1);
  const Eigen::MatrixXd b = random_features(14, 40, 0.7, 0.3, 2);
  const double sample_form = frechet_distance(a, b);
  const double statistics_form = frechet_distance(feature_statistics(a), feature_statistics(b));
  CHECK(sample_form > 1.0);
  // Both forms take square roots of eigenvalues that are exactly zero (centred sets of 9 and 14
  // samples have rank 8 and 13): each such eigenvalue comes out as ± (rounding of its matrix,
  // about n·ε·λ_max) and, where positive, adds its square root, about √(n·ε·λ_max), to the trace
  // of the root. So the forms agree to about √ε relative, not ε, and the last digits follow
  // the summation order of the build (Release and sanitizer builds differ): the checks allow
  // that much.
  CHECK(sample_form == doctest::Approx(statistics_form).epsilon(1e-7));
  // Swapping the sets takes K = A2·A1ᵀ instead of A1·A2ᵀ: the same 9 × 9 product KᵀK, with its
  // one zero eigenvalue, in another rounding; twice (d has −2·tr) √(9·ε·λ_max) bounds the change.
  const double n = 9;
  const double lambda_max =
      std::pow(Eigen::JacobiSVD<Eigen::MatrixXd>((a.rowwise() - a.colwise().mean()) *
                                                 (b.rowwise() - b.colwise().mean()).transpose() /
                                                 std::sqrt(8.0 * 13.0))
                   .singularValues()(0),
               2);
  const double rounding = 2 * std::sqrt(n * std::numeric_limits<double>::epsilon() * lambda_max);
  CHECK(rounding < 1e-8 * sample_form);  // still tight: about 5e-9 relative
  CHECK(std::abs(frechet_distance(b, a) - sample_form) <= rounding);
  CHECK(frechet_distance(a, a) == doctest::Approx(0.0).scale(1.0).epsilon(1e-9));
  // More samples than dimensions: the overload takes the statistics form itself.
  const Eigen::MatrixXd c = random_features(60, 8, 1.0, 0.0, 3);
  const Eigen::MatrixXd d = random_features(50, 8, 2.0, 1.0, 4);
  CHECK(frechet_distance(c, d) ==
        doctest::Approx(frechet_distance(feature_statistics(c), feature_statistics(d))));
}

TEST_CASE("unit: feature statistics are numpy.cov's, and bad sets are refused") {
  Eigen::MatrixXd x(3, 2);
  x << 1, 2, 3, 6, 5, 4;
  const FeatureStatistics s = feature_statistics(x);
  CHECK(s.samples == 3);
  CHECK(s.mean(0) == doctest::Approx(3.0));
  CHECK(s.mean(1) == doctest::Approx(4.0));
  // Deviations (−2, −2), (0, 2), (2, 0), over N − 1 = 2 (numpy.cov gives [[4, 2], [2, 4]]).
  CHECK(s.covariance(0, 0) == doctest::Approx(4.0));
  CHECK(s.covariance(0, 1) == doctest::Approx(2.0));
  CHECK(s.covariance(1, 0) == doctest::Approx(2.0));
  CHECK(s.covariance(1, 1) == doctest::Approx(4.0));
  CHECK_THROWS_AS(feature_statistics(Eigen::MatrixXd(1, 4)), Error);
  Eigen::MatrixXd bad = x;
  bad(1, 1) = std::nan("");
  CHECK_THROWS_AS(feature_statistics(bad), Error);
  CHECK_THROWS_AS(frechet_distance(x, Eigen::MatrixXd::Zero(3, 3)), Error);
}
