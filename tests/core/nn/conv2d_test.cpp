#include "core/nn/conv2d.h"

#include <doctest/doctest.h>

#include "geometry/error.h"
#include "tests/core/nn/gradient_check.h"

using namespace meshinv;
using namespace meshinv::nn;

namespace {

// The definition, one output at a time, in double.
Tensor naive_conv(const Tensor& x, const Conv2d& conv) {
  const Conv2dOptions& o = conv.options();
  const Tensor& w = conv.weight.value;
  Tensor y(conv.output_shape(x.shape()));
  for (int b = 0; b < y.n(); ++b) {
    for (int co = 0; co < y.c(); ++co) {
      for (int i = 0; i < y.h(); ++i) {
        for (int j = 0; j < y.w(); ++j) {
          double sum = o.bias ? conv.bias.value.data()[co] : 0.0;
          for (int ci = 0; ci < x.c(); ++ci) {
            for (int ky = 0; ky < o.kernel_h; ++ky) {
              for (int kx = 0; kx < o.kernel_w; ++kx) {
                const int sy =
                    padded_source(i * o.stride_h - o.pad_h + ky * o.dilation_h, x.h(), o.mode_h);
                const int sx =
                    padded_source(j * o.stride_w - o.pad_w + kx * o.dilation_w, x.w(), o.mode_w);
                if (sy < 0 || sx < 0) continue;
                sum += double(w.at(co, ci, ky, kx)) * x.at(b, ci, sy, sx);
              }
            }
          }
          y.at(b, co, i, j) = float(sum);
        }
      }
    }
  }
  return y;
}

struct Case {
  const char* name;
  Shape input;
  int out;
  Conv2dOptions options;
};

const Case kCases[] = {
    {"3x3 replicate x zero y (generator)",
     {2, 5, 9, 8},
     6,
     {3, 3, 1, 1, 1, 1, PaddingMode::zeros, PaddingMode::replicate, false}},
    {"5x5 replicate x by 2 with bias",
     {1, 4, 7, 6},
     3,
     {5, 5, 1, 1, 2, 2, PaddingMode::zeros, PaddingMode::replicate, true}},
    {"4x4 stride 2 circular x",
     {3, 3, 10, 12},
     5,
     {4, 4, 2, 2, 1, 1, PaddingMode::zeros, PaddingMode::circular, true}},
    {"3x3 circular both stride 1",
     {1, 2, 5, 5},
     3,
     {3, 3, 1, 1, 2, 1, PaddingMode::circular, PaddingMode::circular, true}},
    {"3x3 replicate y stride 2x1",
     {2, 3, 9, 5},
     4,
     {3, 3, 2, 1, 1, 1, PaddingMode::replicate, PaddingMode::zeros, true}},
    {"1x1 pointwise",
     {3, 7, 6, 5},
     4,
     {1, 1, 1, 1, 0, 0, PaddingMode::zeros, PaddingMode::zeros, false}},
    {"3x3 two outputs circular x (direct few-output kernel)",
     {2, 5, 9, 8},
     2,
     {3, 3, 1, 1, 1, 1, PaddingMode::zeros, PaddingMode::circular, true}},
    {"5x5 s2 p2 zero",
     {1, 4, 16, 16},
     8,
     {5, 5, 2, 2, 2, 2, PaddingMode::zeros, PaddingMode::zeros, false}},
    {"4x4 stride 2 zero, odd sizes (space to depth)",
     {2, 3, 11, 9},
     4,
     {4, 4, 2, 2, 1, 1, PaddingMode::zeros, PaddingMode::zeros, true}},
    {"6x4 stride 3x2 replicate y circular x (space to depth)",
     {1, 2, 13, 10},
     3,
     {6, 4, 3, 2, 2, 1, PaddingMode::replicate, PaddingMode::circular, true}},
    {"5x5 four inputs circular x (direct input gradient)",
     {2, 4, 9, 12},
     6,
     {5, 5, 1, 1, 2, 2, PaddingMode::zeros, PaddingMode::circular, true}},
    {"3x3 three inputs zero (direct input gradient)",
     {1, 3, 8, 7},
     5,
     {3, 3, 1, 1, 1, 1, PaddingMode::zeros, PaddingMode::zeros, false}},
    // IS-Net's dilated layers (padding = dilation keeps the size), at sizes where the taps reach
    // past both borders, and a wide one (16 in and out: not Winograd, not the few-output kernel).
    {"3x3 dilation 2 zero",
     {2, 5, 9, 8},
     6,
     {3, 3, 1, 1, 2, 2, PaddingMode::zeros, PaddingMode::zeros, true, 2, 2}},
    {"3x3 dilation 8 zero on a 6 x 7 map",
     {1, 4, 6, 7},
     3,
     {3, 3, 1, 1, 8, 8, PaddingMode::zeros, PaddingMode::zeros, true, 8, 8}},
    {"3x3 dilation 4 sixteen channels",
     {1, 16, 16, 16},
     16,
     {3, 3, 1, 1, 4, 4, PaddingMode::zeros, PaddingMode::zeros, true, 4, 4}},
    {"3x3 dilation 3x2 stride 2 replicate x",
     {2, 3, 11, 10},
     4,
     {3, 3, 2, 2, 1, 3, PaddingMode::zeros, PaddingMode::replicate, true, 3, 2}},
    {"2x2 dilation 2 one output",
     {1, 3, 7, 7},
     1,
     {2, 2, 1, 1, 1, 1, PaddingMode::zeros, PaddingMode::zeros, true, 2, 2}},
};

}  // namespace

TEST_CASE("conv2d forward matches the definition for every padding mode and stride") {
  std::mt19937 rng(1);
  for (const Case& c : kCases) {
    INFO(c.name);
    Conv2d conv("conv", c.input.c, c.out, c.options);
    test::fill_normal(conv.weight.value, rng);
    if (c.options.bias) test::fill_normal(conv.bias.value, rng);
    const Tensor x = test::random_tensor(c.input, rng);
    Tensor y;
    conv.forward(x, y);
    const Tensor expected = naive_conv(x, conv);
    REQUIRE(y.shape() == expected.shape());
    CHECK((y.flat() - expected.flat()).cwiseAbs().maxCoeff() < 1e-4f);
  }
}

TEST_CASE("conv2d_backward matches central differences for input weight and bias") {
  std::mt19937 rng(2);
  for (const Case& c : kCases) {
    INFO(c.name);
    Conv2d conv("conv", c.input.c, c.out, c.options);
    test::fill_normal(conv.weight.value, rng, 0.5f);
    if (c.options.bias) test::fill_normal(conv.bias.value, rng);
    Tensor x = test::random_tensor(c.input, rng);
    Tensor y, dx;
    conv.forward(x, y);
    const Tensor upstream = test::random_tensor(y.shape(), rng);
    conv.backward(upstream, &dx, true);
    const auto loss = [&] {
      Tensor out;
      conv.forward(x, out);
      return test::dot(out, upstream);
    };
    test::check_directional_derivatives("input", x, dx, loss, rng);
    const Tensor weight_gradient = conv.weight.gradient;
    test::check_directional_derivatives("weight", conv.weight.value, weight_gradient, loss, rng);
    if (c.options.bias) {
      const Tensor bias_gradient = conv.bias.gradient;
      test::check_directional_derivatives("bias", conv.bias.value, bias_gradient, loss, rng);
    }
    // Gradients accumulate, and the input gradient alone leaves the weights' untouched.
    conv.forward(x, y);
    conv.backward(upstream, &dx, false);
    CHECK(conv.weight.gradient.flat() == weight_gradient.flat());
  }
}

TEST_CASE("conv2d with bands spanning many rows and a large batch agrees with the definition") {
  std::mt19937 rng(3);
  // 64 channels × 9 taps × 40 columns: several bands per sample, both backward paths.
  for (const int batch : {1, 5}) {
    Conv2d conv("big", 64, 16,
                {3, 3, 1, 1, 1, 1, PaddingMode::zeros, PaddingMode::replicate, false});
    test::fill_normal(conv.weight.value, rng, 0.1f);
    Tensor x = test::random_tensor({batch, 64, 70, 40}, rng);
    Tensor y, dx;
    conv.forward(x, y);
    CHECK((y.flat() - naive_conv(x, conv).flat()).cwiseAbs().maxCoeff() < 1e-4f);
    const Tensor upstream = test::random_tensor(y.shape(), rng);
    conv.backward(upstream, &dx, true);
    const auto loss = [&] {
      Tensor out;
      conv.forward(x, out);
      return test::dot(out, upstream);
    };
    test::check_directional_derivatives("input", x, dx, loss, rng, 1e-2f, 2e-3, 1);
  }
}

TEST_CASE("conv2d rejects inputs it cannot read by name") {
  Conv2d conv("blk1.conv1", 4, 4, {});
  Tensor y;
  CHECK_THROWS_WITH_AS(conv.forward(Tensor(1, 3, 8, 8), y),
                       doctest::Contains("blk1.conv1.weight: input has 3 channels"), Error);
  CHECK_THROWS_WITH_AS(conv.forward(Tensor(1, 4, 1, 8), y),
                       doctest::Contains("smaller than the kernel"), Error);
  CHECK_THROWS_AS(Conv2d("bad", 0, 4, {}), Error);
  Conv2dOptions dilated;
  dilated.dilation_h = 0;
  CHECK_THROWS_WITH_AS(Conv2d("bad", 4, 4, dilated), doctest::Contains("dilation"), Error);
  // A 3 × 3 kernel with dilation 4 spans 9 rows: an unpadded 8-row input is too small.
  dilated.dilation_h = dilated.dilation_w = 4;
  Conv2d wide("wide", 4, 4, dilated);
  CHECK_THROWS_WITH_AS(wide.forward(Tensor(1, 4, 8, 9), y),
                       doctest::Contains("smaller than the kernel"), Error);
}
