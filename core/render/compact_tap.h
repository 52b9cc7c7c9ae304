#pragma once
// A bilinear tap (geometry/bilinear.h) in 16 bytes instead of 24, as the renderer keeps one per
// covered pixel from its forward pass for its backward: the array is written once and read three
// times per call and does not stay in cache between them, so its size is memory traffic.
#include <cstdint>

#include "geometry/bilinear.h"

namespace meshinv::render {

// Texel indices fit 16 bits: the renderer refuses larger textures.
inline constexpr int kMaxCompactTapTexels = 1 << 16;

struct CompactTap {
  std::uint16_t x0, x1, y0, y1;
  float wx, wy;
};

inline CompactTap compact_tap(const BilinearTap& t) {
  return {std::uint16_t(t.x0),
          std::uint16_t(t.x1),
          std::uint16_t(t.y0),
          std::uint16_t(t.y1),
          t.wx,
          t.wy};
}

inline BilinearTap expand_tap(const CompactTap& t) {
  BilinearTap tap;
  tap.x0 = t.x0, tap.x1 = t.x1, tap.y0 = t.y0, tap.y1 = t.y1, tap.wx = t.wx, tap.wy = t.wy;
  return tap;
}

}  // namespace meshinv::render
