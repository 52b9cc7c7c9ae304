#pragma once
// The rasterizer's inner loops: one face evaluated at kSpanLanes consecutive pixel centres of one
// row at once, on FloatLanes (geometry/float_lanes.h: one AVX-512 register per quantity). The
// scalar per-pixel functions of triangle_math.h define what they compute, and the tests compare
// the two.
#include <cstdint>
#include <cstring>

#include "core/render/triangle_math.h"
#include "geometry/float_lanes.h"

namespace meshinv::render {

inline constexpr int kSpanLanes = kFloatLanes;

inline constexpr FloatLanes kLaneOffsets = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15};

// exp(−x) per lane for x in [0, 87], ≤ 2 ulp: Cephes' expf polynomial after reduction by ln 2.
inline FloatLanes exp_negative(const FloatLanes& x) {
  // Round x·log2(e) to the nearest integer n by adding 1.5·2²³ (n lands in the low mantissa bits).
  constexpr float kRoundingShift = 12582912.0f;
  const FloatLanes shifted = x * 1.44269504f + kRoundingShift;
  const FloatLanes n = shifted - kRoundingShift;
  IntLanes n_int;
  std::memcpy(&n_int, &shifted, sizeof n_int);
  n_int -= 0x4B400000;
  const FloatLanes r = (n * 0.693359375f - x) + n * -2.12194440e-4f;  // n·ln 2 − x, |r| ≤ 0.35
  FloatLanes p = FloatLanes{} + 1.9875691500e-4f;
  p = p * r + 1.3981999507e-3f;
  p = p * r + 8.3334519073e-3f;
  p = p * r + 4.1665795894e-2f;
  p = p * r + 1.6666665459e-1f;
  p = p * r + 5.0000001201e-1f;
  p = p * r * r + r + 1.0f;
  const IntLanes scale_bits = (127 - n_int) << 23;  // 2^−n
  FloatLanes scale;
  std::memcpy(&scale, &scale_bits, sizeof scale);
  return p * scale;
}

// soft_miss per lane (1 − exp(−x), x ≥ 0): the Taylor series where 1 − exp(−x) would cancel
// (x ≤ 0.5; ten terms leave < 1e-10 relative error), exp_negative beyond, exactly 1 past x = 17.
inline FloatLanes soft_miss(const FloatLanes& x) {
  FloatLanes series = 1.0f - x * (1.0f / 10);
  for (int k = 9; k >= 2; --k) series = 1.0f - x * (1.0f / float(k)) * series;
  const FloatLanes small = x * series;
  const FloatLanes large = 1.0f - exp_negative(x < 17.0f ? x : 17.0f);
  const FloatLanes miss = x > 0.5f ? large : small;
  return x > 17.0f ? 1.0f : miss;
}

// Barycentric weight i of the face at pixel centres (col + l, row).
inline FloatLanes span_barycentric(const BarycentricPlanes& planes, int i, int col, int row) {
  const float start =
      planes.c[i] + planes.x[i] * float(col - planes.col0) + planes.y[i] * float(row - planes.row0);
  return start + planes.x[i] * kLaneOffsets;
}

// Depth test of one face at pixel centres (col + l, row), l < lanes: where the face covers the
// centre (all three barycentrics ≥ 0) and its interpolated depth beats `nearest`, it replaces
// `nearest` and `winner` (both kSpanLanes long).
inline void span_depth_test(const BarycentricPlanes& planes, const Eigen::Vector3f& z, int face,
                            int col, int row, int lanes, float* nearest, int* winner) {
  const FloatLanes w0 = span_barycentric(planes, 0, col, row);
  const FloatLanes w1 = span_barycentric(planes, 1, col, row);
  const FloatLanes w2 = span_barycentric(planes, 2, col, row);
  const FloatLanes depth = w0 * z[0] + w1 * z[1] + w2 * z[2];
  const FloatLanes old_depth = load_lanes(nearest);
  const IntLanes wins =
      (kLaneOffsets < float(lanes)) & (w0 >= 0) & (w1 >= 0) & (w2 >= 0) & (depth > old_depth);
  store_lanes(wins ? depth : old_depth, nearest);
  store_lanes(wins ? IntLanes{} + face : load_lanes(winner), winner);
}

// For the soft pass, at pixel centres (col + l, row): whether the face covers the centre (≠ 0),
// and else boundary_distance2's feature and t there and the face's miss factor soft_miss(σ·d²).
struct SpanSoftTerms {
  float miss[kSpanLanes], t[kSpanLanes];
  int feature[kSpanLanes], inside[kSpanLanes];
};

inline void span_soft_terms(const BarycentricPlanes& planes, const std::array<Vec2, 3>& v,
                            const TriangleEdges& edges, float sigma, int col, int row, int width,
                            int height, SpanSoftTerms& out) {
  const IntLanes inside = (span_barycentric(planes, 0, col, row) >= 0) &
                          (span_barycentric(planes, 1, col, row) >= 0) &
                          (span_barycentric(planes, 2, col, row) >= 0);
  // Pixel centre x = (2·col + 1 − W)/W, y = (H − 2·row − 1)/H.
  const FloatLanes px = (float(2 * col + 1 - width) + 2.0f * kLaneOffsets) * (1.0f / float(width));
  const float py = float(height - 2 * row - 1) * (1.0f / float(height));
  FloatLanes best = {}, t = {};
  IntLanes feature = {};
  for (int i = 0; i < 3; ++i) {
    const FloatLanes rx = px - v[size_t(i)].x();
    const float ry = py - v[size_t(i)].y();
    const FloatLanes d = rx * rx + ry * ry;
    const IntLanes closer = i == 0 ? IntLanes{} - 1 : IntLanes(d < best);
    best = closer ? d : best;
    feature = closer ? IntLanes{} + i : feature;
  }
  for (int i = 0; i < 3; ++i) {
    if (edges.inverse_length2[size_t(i)] == 0) continue;
    const FloatLanes rx = px - v[size_t(i)].x();
    const float ry = py - v[size_t(i)].y();
    const float ex = edges.edge[size_t(i)].x(), ey = edges.edge[size_t(i)].y();
    const FloatLanes s = (rx * ex + ry * ey) * edges.inverse_length2[size_t(i)];
    const FloatLanes fx = rx - s * ex, fy = ry - s * ey;
    const FloatLanes d = fx * fx + fy * fy;
    const IntLanes closer = (s >= 0) & (s <= 1) & (d < best);
    best = closer ? d : best;
    feature = closer ? IntLanes{} + (3 + i) : feature;
    t = closer ? s : t;
  }
  store_lanes(soft_miss(sigma * best), out.miss);
  store_lanes(t, out.t);
  store_lanes(feature, out.feature);
  store_lanes(inside, out.inside);
}

}  // namespace meshinv::render
