#include "core/nn/bf16_products.h"

#include <doctest/doctest.h>

#include <random>
#include <vector>

#include "core/nn/precision.h"

using namespace meshinv::nn;

namespace {

// left · right in double over the bf16-rounded operands: what the kernel must give up to its
// fp32 sums.
std::vector<double> rounded_product(const std::vector<float>& left, const std::vector<float>& right,
                                    int rows, int depth, int columns, int left_stride,
                                    int right_stride, std::vector<double>& magnitude) {
  std::vector<double> result(size_t(rows) * columns, 0.0);
  magnitude.assign(result.size(), 0.0);
  for (int r = 0; r < rows; ++r) {
    for (int j = 0; j < columns; ++j) {
      for (int d = 0; d < depth; ++d) {
        const double term = double(bf16::round_to_bf16(left[size_t(r) * left_stride + d])) *
                            bf16::round_to_bf16(right[size_t(d) * right_stride + j]);
        result[size_t(r) * columns + j] += term;
        magnitude[size_t(r) * columns + j] += std::abs(term);
      }
    }
  }
  return result;
}

}  // namespace

TEST_CASE("bf16 products equal the exact product of the bf16-rounded operands") {
  if (!bf16_products_available()) {
    MESSAGE("skipped: this CPU has no AVX512_BF16");
    return;
  }
  std::mt19937 rng(21);
  std::normal_distribution<float> normal;
  // Rows around the register block of 8, odd depths (a zero partner), columns around 16 and 32.
  for (const int rows : {1, 7, 8, 13, 64}) {
    for (const int depth : {1, 2, 3, 127, 256}) {
      for (const int columns : {1, 15, 16, 17, 33, 128}) {
        INFO("rows " << rows << ", depth " << depth << ", columns " << columns);
        const int left_stride = depth + 3, right_stride = columns + 5, result_stride = columns + 2;
        std::vector<float> left(size_t(rows) * left_stride), right(size_t(depth) * right_stride);
        for (float& v : left) v = normal(rng);
        for (float& v : right) v = normal(rng);
        std::vector<uint32_t> packed_left(bf16::packed_left_words(rows, depth)),
            packed_right(bf16::packed_right_words(depth, columns));
        bf16::pack_left(left.data(), rows, depth, left_stride, packed_left.data());
        bf16::pack_right(right.data(), depth, columns, right_stride, packed_right.data());
        const float untouched = -12345.0f;
        std::vector<float> result(size_t(rows) * result_stride, untouched);
        bf16::multiply(packed_left.data(), rows, depth, packed_right.data(), columns, result.data(),
                       result_stride);
        std::vector<double> magnitude;
        const std::vector<double> expected = rounded_product(left, right, rows, depth, columns,
                                                             left_stride, right_stride, magnitude);
        double worst = 0.0;
        for (int r = 0; r < rows; ++r) {
          for (int j = 0; j < columns; ++j) {
            const size_t i = size_t(r) * columns + j;
            worst = std::max(worst, std::abs(result[size_t(r) * result_stride + j] - expected[i]) /
                                        (magnitude[i] + 1e-30));
          }
          // Columns past the result's width are not written.
          CHECK(result[size_t(r) * result_stride + columns] == untouched);
        }
        // fp32 sums of `depth` products: a few float epsilons of Σ|term|.
        CHECK(worst <= 4e-7 * std::max(1.0, std::sqrt(double(depth))));
      }
    }
  }
}

TEST_CASE("bf16 rounding is to the nearest value, ties to even") {
  if (!bf16_products_available()) {
    MESSAGE("skipped: this CPU has no AVX512_BF16");
    return;
  }
  CHECK(bf16::round_to_bf16(1.0f) == 1.0f);
  // 1 + 2⁻⁸ lies halfway between 1 and 1 + 2⁻⁷: ties go to the even mantissa, 1.
  CHECK(bf16::round_to_bf16(1.0f + 1.0f / 256.0f) == 1.0f);
  CHECK(bf16::round_to_bf16(1.0f + 3.0f / 256.0f) == 1.0f + 4.0f / 256.0f);
  CHECK(bf16::round_to_bf16(1.0f + 1.0f / 200.0f) == 1.0f + 1.0f / 128.0f);
  CHECK(bf16::round_to_bf16(-3.0f) == -3.0f);
}
