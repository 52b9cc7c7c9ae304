#include "core/nn/resize_bilinear.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "geometry/error.h"
#include "tests/core/nn/gradient_check.h"

using namespace meshinv;
using namespace meshinv::nn;

namespace {

// ONNX Resize's definition (linear, half_pixel), in double: each output pixel interpolates the
// four inputs around its centre mapped back to the input, the position clamped to the input.
Tensor naive_resize(const Tensor& x, int out_h, int out_w) {
  const auto source = [](int o, int input, int output, int& first, int& second) {
    double position = (o + 0.5) * double(input) / output - 0.5;
    position = std::clamp(position, 0.0, double(input - 1));
    first = int(std::floor(position));
    second = std::min(first + 1, input - 1);
    return position - first;
  };
  Tensor y(x.n(), x.c(), out_h, out_w);
  for (int b = 0; b < x.n(); ++b) {
    for (int c = 0; c < x.c(); ++c) {
      for (int i = 0; i < out_h; ++i) {
        int r0 = 0, r1 = 0;
        const double wy = source(i, x.h(), out_h, r0, r1);
        for (int j = 0; j < out_w; ++j) {
          int c0 = 0, c1 = 0;
          const double wx = source(j, x.w(), out_w, c0, c1);
          y.at(b, c, i, j) =
              float((1 - wy) * ((1 - wx) * x.at(b, c, r0, c0) + wx * x.at(b, c, r0, c1)) +
                    wy * ((1 - wx) * x.at(b, c, r1, c0) + wx * x.at(b, c, r1, c1)));
        }
      }
    }
  }
  return y;
}

}  // namespace

TEST_CASE("bilinear half-pixel resize matches PyTorch's values and the definition at any size") {
  // F.interpolate(x, size=(3, 5), mode='bilinear', align_corners=False) and size (1, 2).
  Tensor x(1, 1, 2, 3), y;
  const float values[] = {0, 1, 2, 3, 5, 9};
  std::copy(values, values + 6, x.data());
  resize_bilinear(x, 3, 5, y);
  const float expected[] = {0.0f, 0.4f, 1.0f, 1.6f, 2.0f, 1.5f, 2.1f, 3.0f,
                            4.5f, 5.5f, 3.0f, 3.8f, 5.0f, 7.4f, 9.0f};
  REQUIRE(y.shape() == Shape{1, 1, 3, 5});
  for (int i = 0; i < 15; ++i) CHECK(y.data()[i] == doctest::Approx(expected[i]).epsilon(1e-6));
  resize_bilinear(x, 1, 2, y);
  CHECK(y.data()[0] == doctest::Approx(1.875f));
  CHECK(y.data()[1] == doctest::Approx(4.875f));

  std::mt19937 rng(32);
  struct Case {
    Shape input;
    int out_h, out_w;
  };
  // IS-Net's 2× steps, its 512 → 1024 output, odd and shrinking sizes; one output buffer reused.
  for (const Case& c :
       {Case{{1, 3, 16, 16}, 32, 32}, Case{{2, 2, 7, 5}, 14, 9}, Case{{1, 1, 64, 64}, 128, 128},
        Case{{1, 2, 9, 12}, 4, 5}, Case{{1, 1, 1, 1}, 3, 2}, Case{{1, 4, 33, 17}, 33, 17}}) {
    INFO(c.input.to_string(), " to ", c.out_h, " x ", c.out_w);
    const Tensor input = test::random_tensor(c.input, rng);
    resize_bilinear(input, c.out_h, c.out_w, y);
    const Tensor reference = naive_resize(input, c.out_h, c.out_w);
    REQUIRE(y.shape() == reference.shape());
    CHECK((y.flat() - reference.flat()).cwiseAbs().maxCoeff() < 1e-5f);
  }
  CHECK_THROWS_WITH_AS(resize_bilinear(x, 0, 4, y), doctest::Contains("empty size"), Error);
}
