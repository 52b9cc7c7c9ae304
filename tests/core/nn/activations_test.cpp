#include "core/nn/activations.h"

#include <doctest/doctest.h>

#include <cmath>

#include "core/nn/pooling.h"
#include "core/nn/upsample.h"
#include "tests/core/nn/gradient_check.h"

using namespace meshinv;
using namespace meshinv::nn;

namespace {

// Inputs kept away from the kinks at 0 (|x| ≥ 0.1), so that a step of 1e-2 never crosses one.
Tensor away_from_zero(Shape shape, std::mt19937& rng) {
  Tensor x = test::random_tensor(shape, rng);
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    float& v = x.data()[i];
    v = v >= 0 ? v + 0.1f : v - 0.1f;
  }
  return x;
}

}  // namespace

TEST_CASE("pointwise activation backward passes match central differences") {
  std::mt19937 rng(10);
  Tensor x = away_from_zero({2, 3, 5, 4}, rng);
  const Tensor upstream = test::random_tensor(x.shape(), rng);
  Tensor y, dx;

  leaky_relu(x, kLeakyReluSlope, y);
  CHECK(y.data()[0] == (x.data()[0] > 0 ? x.data()[0] : 0.2f * x.data()[0]));
  leaky_relu_backward(x, upstream, kLeakyReluSlope, dx);
  test::check_directional_derivatives(
      "leaky relu", x, dx,
      [&] {
        Tensor out;
        leaky_relu(x, kLeakyReluSlope, out);
        return test::dot(out, upstream);
      },
      rng, 1e-3f);

  relu_backward(x, upstream, dx);
  test::check_directional_derivatives(
      "relu", x, dx,
      [&] {
        Tensor out;
        relu(x, out);
        return test::dot(out, upstream);
      },
      rng, 1e-3f);

  tanh(x, y);
  tanh_backward(y, upstream, dx);
  test::check_directional_derivatives(
      "tanh", x, dx,
      [&] {
        Tensor out;
        tanh(x, out);
        return test::dot(out, upstream);
      },
      rng);

  sigmoid(x, y);
  CHECK(y.data()[1] == doctest::Approx(1.0 / (1.0 + std::exp(-double(x.data()[1])))));
  sigmoid_backward(y, upstream, dx);
  test::check_directional_derivatives(
      "sigmoid", x, dx,
      [&] {
        Tensor out;
        sigmoid(x, out);
        return test::dot(out, upstream);
      },
      rng);

  // In place.
  Tensor z = x;
  leaky_relu(z, kLeakyReluSlope, z);
  leaky_relu(x, kLeakyReluSlope, y);
  CHECK(z.flat() == y.flat());
}

TEST_CASE("upsampling and pooling backward passes match central differences") {
  std::mt19937 rng(11);
  Tensor x = test::random_tensor({2, 3, 6, 8}, rng);
  Tensor y, dx;

  upsample_nearest2x(x, y);
  CHECK(y.shape() == Shape{2, 3, 12, 16});
  CHECK(y.at(1, 2, 5, 7) == x.at(1, 2, 2, 3));
  Tensor upstream = test::random_tensor(y.shape(), rng);
  upsample_nearest2x_backward(upstream, dx);
  test::check_directional_derivatives(
      "upsample", x, dx,
      [&] {
        Tensor out;
        upsample_nearest2x(x, out);
        return test::dot(out, upstream);
      },
      rng);

  average_pool(x, 3, y);
  CHECK(y.shape() == Shape{2, 3, 2, 2});
  upstream = test::random_tensor(y.shape(), rng);
  average_pool_backward(upstream, 3, x.shape(), dx);
  test::check_directional_derivatives(
      "average pool", x, dx,
      [&] {
        Tensor out;
        average_pool(x, 3, out);
        return test::dot(out, upstream);
      },
      rng);

  MaxPool2x2 pool;
  pool.forward(x, y);
  CHECK(y.at(0, 1, 2, 3) ==
        std::max({x.at(0, 1, 4, 6), x.at(0, 1, 4, 7), x.at(0, 1, 5, 6), x.at(0, 1, 5, 7)}));
  upstream = test::random_tensor(y.shape(), rng);
  pool.backward(upstream, dx);
  // Normal inputs are distinct: a step of 1e-4 does not change which one is the maximum.
  test::check_directional_derivatives(
      "max pool", x, dx,
      [&] {
        MaxPool2x2 other;
        Tensor out;
        other.forward(x, out);
        return test::dot(out, upstream);
      },
      rng, 1e-4f, 1e-2);
}
