#include "core/nn/bf16_products.h"

#include <immintrin.h>

namespace meshinv::nn::bf16 {
namespace {

constexpr int kRowGroup = 8;      // rows per register block: 8 broadcasts per depth pair
constexpr int kColumnGroup = 16;  // fp32 lanes of a zmm register

int pairs_of(int depth) { return (depth + 1) / 2; }
int padded_columns(int columns) {
  return (columns + kColumnGroup - 1) / kColumnGroup * kColumnGroup;
}

uint16_t to_bf16_bits(float value) {
  uint32_t bits;
  __builtin_memcpy(&bits, &value, sizeof bits);
  if ((bits & 0x7fffffffu) > 0x7f800000u) return uint16_t((bits >> 16) | 0x40u);  // quiet NaN
  return uint16_t((bits + 0x7fffu + ((bits >> 16) & 1u)) >> 16);
}

// kVectors × 16 result columns of 8 rows: 8 × kVectors accumulators stay in registers through
// the depth loop; each depth pair loads kVectors words of the right operand and broadcasts one
// word per row.
template <int kVectors>
void row_group_product(const uint32_t* left, const uint32_t* right, int pairs, int right_stride,
                       int rows, int columns, float* result, int result_stride) {
  __m512 sums[kRowGroup][kVectors];
  for (int r = 0; r < kRowGroup; ++r)
    for (int v = 0; v < kVectors; ++v) sums[r][v] = _mm512_setzero_ps();
  for (int p = 0; p < pairs; ++p) {
    const uint32_t* b = right + size_t(p) * size_t(right_stride);
    __m512bh words[kVectors];
    for (int v = 0; v < kVectors; ++v)
      words[v] = (__m512bh)_mm512_loadu_si512(b + v * kColumnGroup);
    const uint32_t* a = left + size_t(p) * kRowGroup;
    for (int r = 0; r < kRowGroup; ++r) {
      const __m512bh pair = (__m512bh)_mm512_set1_epi32(int(a[r]));
      for (int v = 0; v < kVectors; ++v) sums[r][v] = _mm512_dpbf16_ps(sums[r][v], pair, words[v]);
    }
  }
  for (int r = 0; r < rows; ++r) {
    for (int v = 0; v < kVectors; ++v) {
      const int lanes = columns - v * kColumnGroup;
      if (lanes <= 0) break;
      const __mmask16 mask =
          lanes >= kColumnGroup ? __mmask16(0xffff) : __mmask16((1u << lanes) - 1);
      _mm512_mask_storeu_ps(result + size_t(r) * size_t(result_stride) + v * kColumnGroup, mask,
                            sums[r][v]);
    }
  }
}

}  // namespace

size_t packed_left_words(int rows, int depth) {
  return size_t((rows + kRowGroup - 1) / kRowGroup) * kRowGroup * size_t(pairs_of(depth));
}

size_t packed_right_words(int depth, int columns) {
  return size_t(pairs_of(depth)) * size_t(padded_columns(columns));
}

void pack_left(const float* left, int rows, int depth, int stride, uint32_t* packed) {
  const int pairs = pairs_of(depth);
  const int groups = (rows + kRowGroup - 1) / kRowGroup;
  for (int g = 0; g < groups; ++g) {
    for (int p = 0; p < pairs; ++p) {
      for (int r = 0; r < kRowGroup; ++r) {
        const int row = g * kRowGroup + r;
        const auto value = [&](int d) -> uint32_t {
          return row < rows && d < depth
                     ? to_bf16_bits(left[size_t(row) * size_t(stride) + size_t(d)])
                     : 0u;
        };
        *packed++ = value(2 * p) | value(2 * p + 1) << 16;
      }
    }
  }
}

void pack_right(const float* right, int depth, int columns, int stride, uint32_t* packed) {
  const int pairs = pairs_of(depth);
  const int padded = padded_columns(columns);
  // After the conversion a register holds bf16(even row) in its low 16 halves and bf16(odd row) in
  // its high 16; this permutation interleaves them into pairs.
  alignas(64) uint16_t order[2 * kColumnGroup];
  for (int i = 0; i < kColumnGroup; ++i) {
    order[2 * i] = uint16_t(i);
    order[2 * i + 1] = uint16_t(kColumnGroup + i);
  }
  const __m512i interleave = _mm512_load_si512(order);
  for (int p = 0; p < pairs; ++p) {
    const float* even = right + size_t(2 * p) * size_t(stride);
    const float* odd = 2 * p + 1 < depth ? even + stride : nullptr;
    uint32_t* out = packed + size_t(p) * size_t(padded);
    for (int j = 0; j < padded; j += kColumnGroup) {
      const int lanes = columns - j;
      const __mmask16 mask = lanes >= kColumnGroup ? __mmask16(0xffff)
                             : lanes > 0           ? __mmask16((1u << lanes) - 1)
                                                   : __mmask16(0);
      const __m512 low = _mm512_maskz_loadu_ps(mask, even + j);
      const __m512 high = odd ? _mm512_maskz_loadu_ps(mask, odd + j) : _mm512_setzero_ps();
      const __m512i halves = (__m512i)_mm512_cvtne2ps_pbh(high, low);
      _mm512_storeu_si512(out + j, _mm512_permutexvar_epi16(interleave, halves));
    }
  }
}

void multiply(const uint32_t* packed_left, int rows, int depth, const uint32_t* packed_right,
              int columns, float* result, int result_stride) {
  const int pairs = pairs_of(depth);
  const int padded = padded_columns(columns);
  const int groups = (rows + kRowGroup - 1) / kRowGroup;
  // Column blocks outside: a block of the right operand (pairs × 32 words, 16 KiB at depth 256)
  // stays in L1 while every row group passes over it.
  for (int j = 0; j < padded; j += 2 * kColumnGroup) {
    for (int g = 0; g < groups; ++g) {
      const uint32_t* a = packed_left + size_t(g) * kRowGroup * size_t(pairs);
      const int group_rows = rows - g * kRowGroup < kRowGroup ? rows - g * kRowGroup : kRowGroup;
      float* out = result + size_t(g) * kRowGroup * size_t(result_stride) + j;
      if (padded - j >= 2 * kColumnGroup) {
        row_group_product<2>(a, packed_right + j, pairs, padded, group_rows, columns - j, out,
                             result_stride);
      } else {
        row_group_product<1>(a, packed_right + j, pairs, padded, group_rows, columns - j, out,
                             result_stride);
      }
    }
  }
}

float round_to_bf16(float value) {
  const uint32_t bits = uint32_t(to_bf16_bits(value)) << 16;
  float result;
  __builtin_memcpy(&result, &bits, sizeof result);
  return result;
}

}  // namespace meshinv::nn::bf16
