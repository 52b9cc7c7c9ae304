#pragma once
// Matrix products with bf16 operands and fp32 sums, on AVX512_BF16 (`vdpbf16ps`: each fp32 lane
// adds the products of one pair of bf16 values, twice the multiplies of an fp32 FMA per
// instruction). result (rows × columns) = left (rows × depth) · right (depth × columns): both
// operands are rounded to bf16 (nearest even) while they are packed, the sums stay fp32.
//
// The operands are packed into the instruction's layout, bf16 pairs along the depth held as one
// 32-bit word: the left one once per kernel (rows in groups of 8, zero-padded; a Winograd layer
// packs its 36 transformed kernels when the weights change), the right one per product (depth
// pairs × columns padded to 16). An odd depth gets a zero partner.
//
// This file's .cpp is compiled for AVX-512 + BF16 on its own (with MESHINV_NATIVE=OFF too) and
// includes no header with inline library code, so nothing compiled for that target can be picked
// by the linker for another translation unit. Call it only where `bf16_products_available()`
// (core/nn/precision.h) holds.
#include <cstddef>
#include <cstdint>

namespace meshinv::nn::bf16 {

// Words (bf16 pairs) of the packed operands.
size_t packed_left_words(int rows, int depth);
size_t packed_right_words(int depth, int columns);

// left(r, d) = left[r · stride + d].
void pack_left(const float* left, int rows, int depth, int stride, uint32_t* packed);
// right(d, j) = right[d · stride + j].
void pack_right(const float* right, int depth, int columns, int stride, uint32_t* packed);

// result[r · result_stride + j] = Σ_d left(r, d) · right(d, j) for r < rows, j < columns.
void multiply(const uint32_t* packed_left, int rows, int depth, const uint32_t* packed_right,
              int columns, float* result, int result_stride);

// An fp32 value rounded to the nearest bf16 and widened back: what the products see.
float round_to_bf16(float value);

}  // namespace meshinv::nn::bf16
