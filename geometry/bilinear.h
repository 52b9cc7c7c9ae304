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
  // u in [0, 1] gives x in [−1, W − 1]; only far-off u needs the division.
  int x = int(fx);
  if (x < 0 || x >= width) x %= width;
  tap.x0 = x < 0 ? x + width : x;
  tap.x1 = tap.x0 + 1 == width ? 0 : tap.x0 + 1;

  if (height == 1) return tap;
  double py = (1.0 - double(v)) * (height - 1);
  py = py > 0 ? py : 0.0;  // also maps NaN to row 0
  py = py < height - 1 ? py : double(height - 1);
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

// sample_bilinear, plus each channel's derivatives d out[c] / du and d out[c] / dv, from the same
// texel loads (the renderer keeps them from its forward pass for the uv part of its backward).
inline void sample_bilinear_with_derivatives(const PlanarMap& map, const BilinearTap& t, float* out,
                                             float* d_du, float* d_dv) {
  const Eigen::Index plane = map.plane_size();
  const float* row0 = map.values.data() + Eigen::Index(t.y0) * map.width;
  const float* row1 = map.values.data() + Eigen::Index(t.y1) * map.width;
  // px = u·W − 0.5 and py = (1 − v)(H − 1).
  const float du_scale = float(map.width), dv_scale = -float(map.height - 1);
  const float w00 = (1 - t.wx) * (1 - t.wy), w10 = t.wx * (1 - t.wy);
  const float w01 = (1 - t.wx) * t.wy, w11 = t.wx * t.wy;
  for (int c = 0; c < map.channels; ++c) {
    const Eigen::Index o = c * plane;
    const float a = row0[o + t.x0], b = row0[o + t.x1], e = row1[o + t.x0], f = row1[o + t.x1];
    out[c] = w00 * a + w10 * b + w01 * e + w11 * f;  // the same sum as sample_bilinear
    d_du[c] = du_scale * ((1 - t.wy) * (b - a) + t.wy * (f - e));
    d_dv[c] = dv_scale * ((1 - t.wx) * (e - a) + t.wx * (f - b));
  }
}

}  // namespace meshinv
