#include "core/nn/precision.h"

#include "geometry/error.h"

namespace meshinv::nn {

bool bf16_products_available() {
#if defined(MESHINV_BF16_KERNELS)
  static const bool available =
      __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
      __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bf16");
  return available;
#else
  return false;
#endif
}

Precision resolve_precision(PrecisionRequest request) {
  switch (request) {
    case PrecisionRequest::fp32:
      return Precision::fp32;
    case PrecisionRequest::automatic:
      return bf16_products_available() ? Precision::bf16 : Precision::fp32;
    case PrecisionRequest::bf16:
      if (!bf16_products_available()) {
        throw Error(
            "precision bf16: this CPU (or build) has no AVX512_BF16 products; use --precision fp32 "
            "or auto");
      }
      return Precision::bf16;
  }
  return Precision::fp32;
}

std::string precision_name(Precision precision) {
  return precision == Precision::bf16 ? "bf16" : "fp32";
}

std::string precision_request_name(PrecisionRequest request) {
  switch (request) {
    case PrecisionRequest::fp32:
      return "fp32";
    case PrecisionRequest::bf16:
      return "bf16";
    case PrecisionRequest::automatic:
      return "auto";
  }
  return "fp32";
}

PrecisionRequest parse_precision_request(const std::string& text) {
  if (text == "fp32") return PrecisionRequest::fp32;
  if (text == "bf16") return PrecisionRequest::bf16;
  if (text == "auto") return PrecisionRequest::automatic;
  throw Error("precision: expected fp32, bf16 or auto, got \"" + text + "\"");
}

}  // namespace meshinv::nn
