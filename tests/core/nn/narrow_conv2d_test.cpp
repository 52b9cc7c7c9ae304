#include "core/nn/narrow_conv2d.h"

#include <doctest/doctest.h>

#include <vector>

#include "core/nn/padding.h"
#include "tests/core/nn/gradient_check.h"

using namespace meshinv;
using namespace meshinv::nn;

namespace {

// The visitor sees every (output, input, weight) index triple of the convolution's definition
// whose input is not a padding zero: one loop nest serves both references below.
template <class Visit>
void for_each_tap(const Shape& x, int outs, const Conv2dOptions& o, Visit visit) {
  const int k = o.kernel_h, p = k / 2;
  for (int b = 0; b < x.n; ++b) {
    for (int co = 0; co < outs; ++co) {
      for (int i = 0; i < x.h; ++i) {
        for (int j = 0; j < x.w; ++j) {
          for (int ci = 0; ci < x.c; ++ci) {
            for (int a = 0; a < k; ++a) {
              for (int e = 0; e < k; ++e) {
                const int sy = padded_source(i + a - p, x.h, o.mode_h);
                const int sx = padded_source(j + e - p, x.w, o.mode_w);
                if (sy >= 0 && sx >= 0) visit(b, co, i, j, ci, a, e, sy, sx);
              }
            }
          }
        }
      }
    }
  }
}

// y = conv(x) + bias in double.
Tensor reference_forward(const Tensor& x, const Tensor& weight, const float* bias,
                         const Conv2dOptions& o) {
  const int outs = weight.n();
  std::vector<double> y(size_t(x.n()) * outs * x.h() * x.w());
  const auto at = [&](int b, int co, int i, int j) -> double& {
    return y[((size_t(b) * outs + co) * x.h() + i) * x.w() + j];
  };
  for_each_tap(x.shape(), outs, o,
               [&](int b, int co, int i, int j, int ci, int a, int e, int sy, int sx) {
                 at(b, co, i, j) += double(weight.at(co, ci, a, e)) * x.at(b, ci, sy, sx);
               });
  Tensor out(x.n(), outs, x.h(), x.w());
  for (int b = 0; b < x.n(); ++b) {
    for (int co = 0; co < outs; ++co) {
      for (int i = 0; i < x.h(); ++i) {
        for (int j = 0; j < x.w(); ++j)
          out.at(b, co, i, j) = float(at(b, co, i, j) + (bias ? bias[co] : 0.0));
      }
    }
  }
  return out;
}

// dx = convᵀ(dy), the padding's adjoint included, in double: each tap's product scattered back
// into the input it read.
Tensor reference_input_gradient(const Tensor& dy, const Tensor& weight, const Shape& input,
                                const Conv2dOptions& o) {
  std::vector<double> dx(size_t(input.n) * input.c * input.h * input.w);
  for_each_tap(input, weight.n(), o,
               [&](int b, int co, int i, int j, int ci, int a, int e, int sy, int sx) {
                 dx[((size_t(b) * input.c + ci) * input.h + sy) * input.w + sx] +=
                     double(weight.at(co, ci, a, e)) * dy.at(b, co, i, j);
               });
  Tensor out(input);
  for (size_t q = 0; q < dx.size(); ++q) out.data()[q] = float(dx[q]);
  return out;
}

float max_difference(const Tensor& a, const Tensor& b) {
  REQUIRE(a.shape() == b.shape());
  return (a.flat() - b.flat()).cwiseAbs().maxCoeff();
}

}  // namespace

// Widths below, at and between the 16-column register chunks and the one-vector border chunks,
// for both kernel sizes and every x padding mode; channel counts that leave a remainder after
// the input gradient's 4-channel blocks; 1–4 outputs, batch 1 and 2, with and without bias.
TEST_CASE("narrow_conv2d and its input gradient match the definition at every width") {
  std::mt19937 rng(23);
  const int widths[] = {1,  2,  3,  4,  5,  7,  12, 13, 15,  16, 17,
                        20, 31, 33, 36, 47, 48, 64, 81, 100, 130};
  int variant = 0;
  for (const int k : {3, 5}) {
    for (const PaddingMode mode :
         {PaddingMode::zeros, PaddingMode::replicate, PaddingMode::circular}) {
      for (const int width : widths) {
        ++variant;
        const int outs = 1 + variant % 4, channels = 1 + 4 * (variant % 3) + variant % 2;
        const Shape input{1 + variant % 2, channels, 1 + variant % 6, width};
        Conv2dOptions options{k, k, 1, 1, k / 2, k / 2, PaddingMode::zeros, mode, variant % 3 != 0};
        INFO("kernel " << k << ", x padding " << to_string(mode) << ", " << input.n << " × "
                       << channels << " × " << input.h << " × " << width << " → " << outs);
        REQUIRE(narrow_conv2d_applies(options, outs));
        const Tensor weight = test::random_tensor({outs, channels, k, k}, rng);
        const Tensor bias = test::random_tensor({1, 1, 1, outs}, rng);
        const float* bias_values = options.bias ? bias.data() : nullptr;
        const Tensor x = test::random_tensor(input, rng);
        Tensor y;
        narrow_conv2d(x, weight, bias_values, options, y);
        CHECK(max_difference(y, reference_forward(x, weight, bias_values, options)) < 1e-4f);

        const Tensor dy = test::random_tensor(y.shape(), rng);
        Tensor dx;
        narrow_conv2d_backward(dy, weight, options, dx);
        CHECK(max_difference(dx, reference_input_gradient(dy, weight, input, options)) < 1e-4f);
      }
    }
  }
}

// The generator's texture head (64 → 3, 5 × 5, replicate in x) at a width that is not a
// multiple of the wide chunks and with several rows per thread; the output and input gradient
// rows are written by OpenMP tasks of their own.
TEST_CASE("narrow_conv2d matches the definition on a 64-channel texture-head layer") {
  std::mt19937 rng(5);
  const Conv2dOptions options{5, 5, 1, 1, 2, 2, PaddingMode::zeros, PaddingMode::replicate, true};
  const Shape input{2, 64, 7, 150};
  const Tensor weight = test::random_tensor({3, 64, 5, 5}, rng, 0.1f);
  const Tensor bias = test::random_tensor({1, 1, 1, 3}, rng);
  const Tensor x = test::random_tensor(input, rng);
  Tensor y, dx;
  narrow_conv2d(x, weight, bias.data(), options, y);
  CHECK(max_difference(y, reference_forward(x, weight, bias.data(), options)) < 1e-4f);
  const Tensor dy = test::random_tensor(y.shape(), rng);
  narrow_conv2d_backward(dy, weight, options, dx);
  CHECK(max_difference(dx, reference_input_gradient(dy, weight, input, options)) < 1e-4f);
}
