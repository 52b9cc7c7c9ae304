#include "core/nn/winograd3x3.h"

#include <doctest/doctest.h>

#include "core/nn/conv2d.h"
#include "core/nn/padding.h"
#include "tests/core/nn/gradient_check.h"

using namespace meshinv;
using namespace meshinv::nn;

namespace {

// The 3×3, pad-1 correlation by its definition in double: zero padding in y, `mode` in x.
Tensor direct_conv3x3(const Tensor& x, const Tensor& w, PaddingMode mode) {
  Tensor y(x.n(), w.n(), x.h(), x.w());
  for (int b = 0; b < x.n(); ++b) {
    for (int o = 0; o < w.n(); ++o) {
      for (int i = 0; i < x.h(); ++i) {
        for (int j = 0; j < x.w(); ++j) {
          double sum = 0.0;
          for (int c = 0; c < x.c(); ++c) {
            for (int a = 0; a < 3; ++a) {
              const int sy = padded_source(i + a - 1, x.h(), PaddingMode::zeros);
              if (sy < 0) continue;
              for (int e = 0; e < 3; ++e) {
                const int sx = padded_source(j + e - 1, x.w(), mode);
                if (sx >= 0) sum += double(w.at(o, c, a, e)) * x.at(b, c, sy, sx);
              }
            }
          }
          y.at(b, o, i, j) = float(sum);
        }
      }
    }
  }
  return y;
}

float max_abs(const Tensor& t) { return t.flat().cwiseAbs().maxCoeff(); }

// A Conv2d of the generator's kind that takes the Winograd path (≥ 16 channels, ≥ 64 × 32).
Conv2d block_conv(int in, int out, PaddingMode mode) {
  return Conv2d("block", in, out, {3, 3, 1, 1, 1, 1, PaddingMode::zeros, mode, false});
}

}  // namespace

TEST_CASE("winograd correlation matches the direct 3x3 convolution for every x padding mode") {
  std::mt19937 rng(11);
  // Sizes that are not multiples of the 4 × 4 tile, and tile rows split into several bands.
  for (const PaddingMode mode :
       {PaddingMode::zeros, PaddingMode::replicate, PaddingMode::circular}) {
    for (const Shape shape : {Shape{2, 5, 17, 23}, Shape{1, 3, 4, 4}, Shape{1, 6, 1, 2}}) {
      INFO("mode " << int(mode) << ", input " << shape.to_string());
      const Tensor x = test::random_tensor(shape, rng);
      const Tensor w = test::random_tensor({7, shape.c, 3, 3}, rng, 0.3f);
      WinogradPlan plan;
      plan.out_h = shape.h;
      plan.out_w = shape.w;
      for (int t = 0; t < shape.h + 2; ++t)
        plan.rows.push_back(padded_source(t - 1, shape.h, PaddingMode::zeros));
      for (int t = 0; t < shape.w + 2; ++t)
        plan.columns.push_back(padded_source(t - 1, shape.w, mode));
      for (int j = 0; j < shape.w; ++j) plan.destination.push_back(j);
      plan.accumulate.assign(size_t(shape.w), 0);
      Winograd3x3 winograd;
      winograd.set_kernel(w, false);
      Tensor y(shape.n, 7, shape.h, shape.w);
      winograd.correlate(x, plan, y);
      const Tensor expected = direct_conv3x3(x, w, mode);
      Tensor difference = y;
      difference.flat() -= expected.flat();
      CHECK(max_abs(difference) <= 1e-5f * std::max(1.0f, max_abs(expected)));
    }
  }
}

TEST_CASE("conv2d_backward through winograd matches central differences and is the exact adjoint") {
  std::mt19937 rng(12);
  for (const PaddingMode mode :
       {PaddingMode::replicate, PaddingMode::zeros, PaddingMode::circular}) {
    INFO("mode " << int(mode));
    Conv2d conv = block_conv(16, 24, mode);
    test::fill_normal(conv.weight.value, rng, 0.1f);
    // 65 × 35: partial tiles in both directions, odd width for the border folding.
    Tensor x = test::random_tensor({2, 16, 65, 35}, rng);
    Tensor y, dx;
    conv.forward(x, y);
    const Tensor upstream = test::random_tensor(y.shape(), rng);
    conv.backward(upstream, &dx, false);
    // ⟨dy, conv(x)⟩ = ⟨conv_backward(dy), x⟩: linear in x, so this holds to rounding.
    CHECK(test::dot(upstream, y) == doctest::Approx(test::dot(dx, x)).epsilon(1e-5));
    const auto loss = [&] {
      Tensor out;
      conv.forward(x, out);
      return test::dot(out, upstream);
    };
    test::check_directional_derivatives("input", x, dx, loss, rng, 1e-2f, 2e-3, 2);
    // Against the input gradient by its definition: dx(c, sy, sx) += w(o, c, a, e) · dy(o, i, j).
    Tensor expected(x.shape());
    expected.set_zero();
    for (int b = 0; b < x.n(); ++b) {
      for (int o = 0; o < y.c(); ++o) {
        for (int i = 0; i < y.h(); ++i) {
          for (int j = 0; j < y.w(); ++j) {
            const float g = upstream.at(b, o, i, j);
            for (int c = 0; c < x.c(); ++c) {
              for (int a = 0; a < 3; ++a) {
                const int sy = padded_source(i + a - 1, x.h(), PaddingMode::zeros);
                if (sy < 0) continue;
                for (int e = 0; e < 3; ++e) {
                  const int sx = padded_source(j + e - 1, x.w(), mode);
                  if (sx >= 0) expected.at(b, c, sy, sx) += conv.weight.value.at(o, c, a, e) * g;
                }
              }
            }
          }
        }
      }
    }
    Tensor difference = dx;
    difference.flat() -= expected.flat();
    CHECK(max_abs(difference) <= 1e-5f * std::max(1.0f, max_abs(expected)));
  }
}

TEST_CASE("conv2d re-transforms the winograd kernel when the weights change") {
  std::mt19937 rng(13);
  Conv2d conv = block_conv(16, 16, PaddingMode::replicate);
  test::fill_normal(conv.weight.value, rng, 0.1f);
  const Tensor x = test::random_tensor({1, 16, 64, 32}, rng);
  Tensor first, second;
  conv.forward(x, first);
  conv.weight.value.data()[5] += 1.0f;  // one tap of one kernel, as an optimiser step would
  conv.forward(x, second);
  const Tensor expected = direct_conv3x3(x, conv.weight.value, PaddingMode::replicate);
  Tensor difference = second;
  difference.flat() -= expected.flat();
  CHECK(max_abs(difference) <= 1e-5f * max_abs(expected));
  CHECK(first.flat() != second.flat());
}

TEST_CASE("winograd error at the generator's channel counts stays near float rounding") {
  // 128 channels in, PyTorch-default-like weights (±1/√fan_in), unit inputs: the error per layer
  // that the parity tests see, next to the im2col product's (the same layer on a map below the
  // Winograd size, where Conv2d takes the GEMM path).
  std::mt19937 rng(14);
  const Tensor x = test::random_tensor({1, 128, 16, 16}, rng);
  Conv2d conv = block_conv(128, 32, PaddingMode::replicate);
  std::uniform_real_distribution<float> uniform(-1.0f / 34.0f, 1.0f / 34.0f);
  for (Eigen::Index i = 0; i < conv.weight.value.size(); ++i)
    conv.weight.value.data()[i] = uniform(rng);
  WinogradPlan plan;
  plan.out_h = plan.out_w = 16;
  for (int t = 0; t < 18; ++t) {
    plan.rows.push_back(padded_source(t - 1, 16, PaddingMode::zeros));
    plan.columns.push_back(padded_source(t - 1, 16, PaddingMode::replicate));
  }
  for (int j = 0; j < 16; ++j) plan.destination.push_back(j);
  plan.accumulate.assign(16, 0);
  Winograd3x3 winograd;
  winograd.set_kernel(conv.weight.value, false);
  Tensor y(1, 32, 16, 16), gemm;
  winograd.correlate(x, plan, y);
  conv.forward(x, gemm);
  const Tensor expected = direct_conv3x3(x, conv.weight.value, PaddingMode::replicate);
  Tensor difference = y, gemm_difference = gemm;
  difference.flat() -= expected.flat();
  gemm_difference.flat() -= expected.flat();
  MESSAGE("max error against double: winograd F(4x4,3x3) "
          << max_abs(difference) << ", im2col " << max_abs(gemm_difference) << ", outputs up to "
          << max_abs(expected));
  CHECK(max_abs(difference) <= 1e-5f * max_abs(expected));
}

TEST_CASE("winograd with bf16 channel sums stays within bf16 rounding of the direct convolution") {
  if (!bf16_products_available()) {
    MESSAGE("skipped: this CPU has no AVX512_BF16");
    return;
  }
  // The generator's blk5 layer kind (128 → 128, replicate in x) with PyTorch-default-like weights,
  // forward and input gradient; partial tiles in both directions.
  std::mt19937 rng(15);
  Conv2d conv = block_conv(128, 128, PaddingMode::replicate);
  std::uniform_real_distribution<float> uniform(-1.0f / 34.0f, 1.0f / 34.0f);
  for (Eigen::Index i = 0; i < conv.weight.value.size(); ++i)
    conv.weight.value.data()[i] = uniform(rng);
  const Tensor x = test::random_tensor({2, 128, 66, 34}, rng);
  Tensor fp32_y, fp32_dx, bf16_y, bf16_dx;
  conv.forward(x, fp32_y);
  const Tensor upstream = test::random_tensor(fp32_y.shape(), rng);
  conv.backward(upstream, &fp32_dx, false);
  conv.set_precision(Precision::bf16);
  conv.forward(x, bf16_y);
  conv.backward(upstream, &bf16_dx, false);
  const Tensor expected = direct_conv3x3(x, conv.weight.value, PaddingMode::replicate);
  const float forward_error = test::max_relative_difference(bf16_y, expected);
  const float gradient_error = test::max_relative_difference(bf16_dx, fp32_dx);
  MESSAGE("bf16 winograd, max error / max output: forward " << forward_error << ", input gradient "
                                                            << gradient_error);
  // bf16 keeps 8 mantissa bits (relative rounding 2⁻⁹ ≈ 0.002 per operand), and the output
  // transform's weights up to 8 (64 at a tile's corner) amplify the error of the transformed
  // products, which cancel: seen 0.069 of the largest output at worst and 1.9 % of the mean output
  // on average (the fp32 path: 1e-6). What that does to a reconstruction is measured in
  // docs/performance.md, "bf16 products".
  CHECK(forward_error <= 0.12f);
  CHECK(gradient_error <= 0.12f);
  CHECK(forward_error > 1e-3f);  // the bf16 path did run
  Tensor difference = bf16_y;
  difference.flat() -= expected.flat();
  CHECK(difference.flat().cwiseAbs().mean() <= 0.03f * expected.flat().cwiseAbs().mean());
}
