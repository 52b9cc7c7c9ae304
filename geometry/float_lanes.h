#pragma once
// 16 floats (or ints) side by side, one AVX-512 register each, written with GCC/Clang vector
// extensions (the compiler splits them on narrower targets), and their unaligned loads and
// stores. The rasterizer's spans, the Winograd transforms and the narrow convolutions work on
// these.
#include <cstdint>
#include <cstring>

namespace meshinv {

inline constexpr int kFloatLanes = 16;
using FloatLanes = float __attribute__((vector_size(kFloatLanes * sizeof(float))));
using IntLanes = std::int32_t __attribute__((vector_size(kFloatLanes * sizeof(std::int32_t))));

inline FloatLanes load_lanes(const float* values) {
  FloatLanes lanes;
  std::memcpy(&lanes, values, sizeof lanes);
  return lanes;
}
inline IntLanes load_lanes(const int* values) {
  IntLanes lanes;
  std::memcpy(&lanes, values, sizeof lanes);
  return lanes;
}
inline void store_lanes(const FloatLanes& lanes, float* values) {
  std::memcpy(values, &lanes, sizeof lanes);
}
inline void store_lanes(const IntLanes& lanes, int* values) {
  std::memcpy(values, &lanes, sizeof lanes);
}

}  // namespace meshinv
