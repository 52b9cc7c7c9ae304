// The bf16 products of a build whose compiler or target has no AVX512_BF16: nn/precision.h never
// offers bf16 there, so these are unreachable through it; a direct call gets an error, not a crash.
#include "core/nn/bf16_products.h"
#include "geometry/error.h"

namespace meshinv::nn::bf16 {
namespace {

[[noreturn]] void unavailable() {
  throw Error("bf16 products: this build has no AVX512_BF16 kernels (see nn/precision.h)");
}

}  // namespace

size_t packed_left_words(int, int) { unavailable(); }
size_t packed_right_words(int, int) { unavailable(); }
void pack_left(const float*, int, int, int, uint32_t*) { unavailable(); }
void pack_right(const float*, int, int, int, uint32_t*) { unavailable(); }
void multiply(const uint32_t*, int, int, const uint32_t*, int, float*, int) { unavailable(); }
float round_to_bf16(float) { unavailable(); }

}  // namespace meshinv::nn::bf16
