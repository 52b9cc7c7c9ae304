#pragma once
// Finite-difference checks of the core/nn backward passes: the analytic gradient of
// L(x) = Σ f(x)·upstream against central differences along random directions, in float with a
// step large enough to keep rounding small and tolerances that allow for it.
#include <doctest/doctest.h>

#include <algorithm>
#include <functional>
#include <random>

#include "core/nn/tensor.h"

namespace meshinv::test {

inline void fill_normal(nn::Tensor& tensor, std::mt19937& rng, float scale = 1.0f) {
  std::normal_distribution<float> normal(0.0f, scale);
  for (Eigen::Index i = 0; i < tensor.size(); ++i) tensor.data()[i] = normal(rng);
}

inline nn::Tensor random_tensor(nn::Shape shape, std::mt19937& rng, float scale = 1.0f) {
  nn::Tensor tensor(shape);
  fill_normal(tensor, rng, scale);
  return tensor;
}

// max |a − b| / max |b|: a result's largest error against the expected tensor's scale.
inline float max_relative_difference(const nn::Tensor& a, const nn::Tensor& b) {
  REQUIRE(a.shape() == b.shape());
  const float scale = std::max(1e-30f, b.flat().cwiseAbs().maxCoeff());
  return (a.flat() - b.flat()).cwiseAbs().maxCoeff() / scale;
}

// Σ a·b in double.
inline double dot(const nn::Tensor& a, const nn::Tensor& b) {
  REQUIRE(a.size() == b.size());
  return a.flat().cast<double>().dot(b.flat().cast<double>());
}

// Checks ⟨analytic, d⟩ ≈ (L(x + h·d) − L(x − h·d)) / 2h for `directions` random unit-variance
// directions d, to `tolerance` relative to max(|either|, ‖analytic‖); `loss` evaluates L at the
// current value of `x` (which is restored).
inline void check_directional_derivatives(const std::string& what, nn::Tensor& x,
                                          const nn::Tensor& analytic,
                                          const std::function<double()>& loss, std::mt19937& rng,
                                          float step = 1e-2f, double tolerance = 2e-3,
                                          int directions = 3) {
  REQUIRE(analytic.size() == x.size());
  for (int k = 0; k < directions; ++k) {
    const nn::Tensor direction = random_tensor(x.shape(), rng);
    const nn::Tensor original = x;
    x.flat() = original.flat() + step * direction.flat();
    const double plus = loss();
    x.flat() = original.flat() - step * direction.flat();
    const double minus = loss();
    x = original;
    const double numeric = (plus - minus) / (2.0 * double(step));
    const double exact = dot(analytic, direction);
    // Relative to the typical size of a directional derivative, ‖analytic‖ (d has unit
    // variance), so that a direction nearly orthogonal to the gradient is not held to a relative
    // bound its float rounding cannot meet.
    const double scale =
        std::max({std::abs(numeric), std::abs(exact), analytic.flat().cast<double>().norm(), 1e-6});
    INFO(what << ": analytic " << exact << ", central difference " << numeric);
    CHECK(std::abs(numeric - exact) <= tolerance * scale);
  }
}

}  // namespace meshinv::test
