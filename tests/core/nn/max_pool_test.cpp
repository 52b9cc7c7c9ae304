#include <doctest/doctest.h>

#include <algorithm>

#include "core/nn/pooling.h"
#include "geometry/error.h"
#include "tests/core/nn/gradient_check.h"

using namespace meshinv;
using namespace meshinv::nn;

namespace {

// The definition: each window's maximum over the inputs it covers, windows counted as PyTorch
// does (with ceil, ⌈(size − kernel)/stride⌉ + 1, less one if that last window starts outside x).
Tensor naive_max_pool(const Tensor& x, int kernel, int stride, PoolRounding rounding) {
  const auto windows = [&](int size) {
    int count = (size - kernel) / stride + 1;
    if (rounding == PoolRounding::ceil && (size - kernel) % stride != 0) ++count;
    if ((count - 1) * stride >= size) --count;
    return count;
  };
  Tensor y(x.n(), x.c(), windows(x.h()), windows(x.w()));
  for (int b = 0; b < y.n(); ++b) {
    for (int c = 0; c < y.c(); ++c) {
      for (int i = 0; i < y.h(); ++i) {
        for (int j = 0; j < y.w(); ++j) {
          float best = -1e30f;
          for (int a = 0; a < kernel; ++a) {
            for (int e = 0; e < kernel; ++e) {
              const int r = i * stride + a, s = j * stride + e;
              if (r < x.h() && s < x.w()) best = std::max(best, x.at(b, c, r, s));
            }
          }
          y.at(b, c, i, j) = best;
        }
      }
    }
  }
  return y;
}

}  // namespace

TEST_CASE("max pooling with ceil rounding keeps the partial last windows, as PyTorch's ceil_mode") {
  std::mt19937 rng(31);
  struct Case {
    Shape input;
    int kernel, stride;
    Shape ceil_output;  // F.max_pool2d(..., ceil_mode=True).shape
  };
  for (const Case& c :
       {Case{{1, 1, 5, 7}, 2, 2, {1, 1, 3, 4}}, Case{{1, 1, 3, 3}, 2, 2, {1, 1, 2, 2}},
        Case{{2, 3, 8, 6}, 2, 2, {2, 3, 4, 3}}, Case{{1, 2, 9, 10}, 3, 2, {1, 2, 4, 5}}}) {
    INFO(c.input.to_string(), " kernel ", c.kernel, " stride ", c.stride);
    const Tensor x = test::random_tensor(c.input, rng);
    for (const PoolRounding rounding : {PoolRounding::floor, PoolRounding::ceil}) {
      Tensor y;
      max_pool(x, c.kernel, c.stride, y, rounding);
      const Tensor expected = naive_max_pool(x, c.kernel, c.stride, rounding);
      REQUIRE(y.shape() == expected.shape());
      CHECK(y.flat() == expected.flat());
    }
    Tensor y;
    max_pool(x, c.kernel, c.stride, y, PoolRounding::ceil);
    CHECK(y.shape() == c.ceil_output);
  }
  // An odd 512-wide map pooled down the way IS-Net's RSU7 does, with a reused output buffer.
  Tensor x = test::random_tensor({1, 4, 67, 45}, rng), y;
  for (int level = 0; level < 6; ++level) {
    max_pool(x, 2, 2, y, PoolRounding::ceil);
    CHECK(y.flat() == naive_max_pool(x, 2, 2, PoolRounding::ceil).flat());
    x = y;
  }
  CHECK(x.shape() == Shape{1, 4, 2, 1});
  CHECK_THROWS_AS(max_pool(Tensor(1, 1, 1, 4), 2, 2, y, PoolRounding::ceil), Error);
}
