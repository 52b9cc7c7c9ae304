#pragma once
// One bilinear lookup in a UV map with the reference's conventions (method-reference §1.5, §1.6):
// column u·W − 0.5 with circular wrap in u (pixel centres), row (1 − v)·(H − 1), clamped
// (corner-aligned: v = 1 is row 0). Inline: the renderer does one per pixel.
#include <algorithm>
#include <cmath>

#include "geometry/planar_map.h"

namespace meshinv {

// The four texels and weights of one bilinear lookup.
struct BilinearTap {
  int x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  float wx = 0, wy = 0;  // weights of x1 and y1; x0 and y0 get 1 − wx and 1 − wy
};

// Tap of the sample at (u, v) in a map of width × height texels.
inline BilinearTap bilinear_tap(float u, float v, int width, int height) {
  BilinearTap tap;
  // In double: at 512 texels a float u·W loses ~3e-5 texel, visible against the reference.
  const double px = double(u) * width - 0.5;
  const double fx = std::floor(px);
  tap.wx = float(px - fx);
  const int x = int(fx) % width;
  tap.x0 = x < 0 ? x + width : x;
  tap.x1 = tap.x0 + 1 == width ? 0 : tap.x0 + 1;

  if (height == 1) return tap;
  double py = (1.0 - double(v)) * (height - 1);
  py = std::fmin(std::fmax(py, 0.0), double(height - 1));
  const int y0 = std::min(int(py), height - 2);
  tap.y0 = y0;
  tap.y1 = y0 + 1;
  tap.wy = float(py - y0);
  return tap;
}

// out[c] = map(c, u, v) for every channel.
inline void sample_bilinear(const PlanarMap& map, const BilinearTap& t, float* out) {
  const float w00 = (1 - t.wx) * (1 - t.wy), w10 = t.wx * (1 - t.wy);
  const float w01 = (1 - t.wx) * t.wy, w11 = t.wx * t.wy;
  const Eigen::Index plane = map.plane_size();
  const float* row0 = map.values.data() + Eigen::Index(t.y0) * map.width;
  const float* row1 = map.values.data() + Eigen::Index(t.y1) * map.width;
  for (int c = 0; c < map.channels; ++c) {
    const Eigen::Index o = c * plane;
    out[c] =
        w00 * row0[o + t.x0] + w10 * row0[o + t.x1] + w01 * row1[o + t.x0] + w11 * row1[o + t.x1];
  }
}

// gradient(c, ·) += adjoint of sample_bilinear for an output gradient g[c].
inline void sample_bilinear_adjoint(PlanarMap& gradient, const BilinearTap& t, const float* g) {
  const float w00 = (1 - t.wx) * (1 - t.wy), w10 = t.wx * (1 - t.wy);
  const float w01 = (1 - t.wx) * t.wy, w11 = t.wx * t.wy;
  const Eigen::Index plane = gradient.plane_size();
  float* row0 = gradient.values.data() + Eigen::Index(t.y0) * gradient.width;
  float* row1 = gradient.values.data() + Eigen::Index(t.y1) * gradient.width;
  for (int c = 0; c < gradient.channels; ++c) {
    const Eigen::Index o = c * plane;
    row0[o + t.x0] += w00 * g[c];
    row0[o + t.x1] += w10 * g[c];
    row1[o + t.x0] += w01 * g[c];
    row1[o + t.x1] += w11 * g[c];
  }
}

// Both backward products of one lookup at once, sharing the texel loads: gradient(c, ·) += the
// adjoint for the output gradient g[c], and the return value is Σ_c g[c]·d out[c] / d(u, v).
inline void sample_bilinear_backward(const PlanarMap& map, PlanarMap& gradient,
                                     const BilinearTap& t, const float* g, float& g_u, float& g_v) {
  const float w00 = (1 - t.wx) * (1 - t.wy), w10 = t.wx * (1 - t.wy);
  const float w01 = (1 - t.wx) * t.wy, w11 = t.wx * t.wy;
  const Eigen::Index plane = map.plane_size();
  const Eigen::Index r0 = Eigen::Index(t.y0) * map.width, r1 = Eigen::Index(t.y1) * map.width;
  const float* m = map.values.data();
  float* d = gradient.values.data();
  float su = 0, sv = 0;
  for (int c = 0; c < map.channels; ++c) {
    const Eigen::Index o = c * plane;
    const float a = m[o + r0 + t.x0], b = m[o + r0 + t.x1], e = m[o + r1 + t.x0],
                f = m[o + r1 + t.x1];
    su += g[c] * ((1 - t.wy) * (b - a) + t.wy * (f - e));
    sv += g[c] * ((1 - t.wx) * (e - a) + t.wx * (f - b));
    d[o + r0 + t.x0] += w00 * g[c];
    d[o + r0 + t.x1] += w10 * g[c];
    d[o + r1 + t.x0] += w01 * g[c];
    d[o + r1 + t.x1] += w11 * g[c];
  }
  // px = u·W − 0.5 and py = (1 − v)(H − 1).
  g_u = su * float(map.width);
  g_v = -sv * float(map.height - 1);
}

}  // namespace meshinv
