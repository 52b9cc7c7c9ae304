#pragma once
// The number format of the generator's convolution products. fp32 everywhere is the reference's
// arithmetic; bf16 rounds the operands of the block convolutions' products (the 3×3 Winograd
// channel sums, the im2col and 1×1 products and their input gradients) to bf16 and keeps fp32 sums
// (core/nn/bf16_products.h), twice the multiplies per instruction on AVX512_BF16. Everything
// outside those products (the Winograd transforms, batch norms and activations, the heads, the
// renderer, losses, Adam, the decoder) stays fp32 in both.
#include <string>

namespace meshinv::nn {

enum class Precision { fp32, bf16 };

// What a user asks for; `automatic` is resolved per machine by resolve_precision.
enum class PrecisionRequest { fp32, bf16, automatic };

// Whether this build has the bf16 kernels and this CPU runs them (AVX-512 F/BW/VL and BF16).
bool bf16_products_available();

// fp32 and bf16 as asked (bf16 on a CPU without it throws meshinv::Error naming the CPU's lack);
// `automatic` gives bf16 where available, else fp32: on the 12 val pictures the bf16
// reconstructions stay within the fp32 ones' item-to-item spread (docs/performance.md, "bf16
// products").
Precision resolve_precision(PrecisionRequest request);

// "fp32", "bf16", "auto".
std::string precision_name(Precision precision);
std::string precision_request_name(PrecisionRequest request);
// Throws meshinv::Error for anything but "fp32", "bf16" and "auto".
PrecisionRequest parse_precision_request(const std::string& text);

}  // namespace meshinv::nn
