#include "geometry/half_map.h"

#include <algorithm>
#include <string>

#include "geometry/error.h"

namespace meshinv {
namespace {

// Half-map column of full-map column j (N = half width).
int half_column(int j, int n) {
  if (j < n / 2) return n / 2 - 1 - j;
  if (j < 3 * n / 2) return j - n / 2;
  return n - 1 - (j - 3 * n / 2);
}

void check_even_width(const PlanarMap& map, const char* what) {
  if (map.width <= 0 || map.width % 2 != 0) {
    throw Error(std::string(what) + " width must be even and positive (got " +
                std::to_string(map.width) + ")");
  }
}

void average_row(PlanarMap& map, int c, int y) {
  float sum = 0.0f;
  for (int x = 0; x < map.width; ++x) sum += map.at(c, y, x);
  const float mean = sum / float(map.width);
  for (int x = 0; x < map.width; ++x) map.at(c, y, x) = mean;
}

}  // namespace

PlanarMap half_of_symmetric_map(const PlanarMap& full) {
  if (full.width <= 0 || full.width % 4 != 0) {
    throw Error("a symmetric full map's width must be a positive multiple of 4 (got " +
                std::to_string(full.width) + ")");
  }
  const int n = full.width / 2;
  PlanarMap half(full.channels, full.height, n);
  for (int c = 0; c < full.channels; ++c) {
    for (int y = 0; y < full.height; ++y) {
      for (int x = 0; x < n; ++x) half.at(c, y, x) = full.at(c, y, x + n / 2);
    }
  }
  return half;
}

void symmetrize_half_map(const float* half, int channels, int height, int n, float* full) {
  for (Eigen::Index row = 0; row < Eigen::Index(channels) * height; ++row) {
    const float* in = half + row * n;
    float* out = full + row * 2 * n;
    for (int j = 0; j < 2 * n; ++j) out[j] = in[half_column(j, n)];
  }
}

void symmetrize_half_map_adjoint(const float* full_gradient, int channels, int height, int n,
                                 float* half_gradient) {
  for (Eigen::Index row = 0; row < Eigen::Index(channels) * height; ++row) {
    const float* in = full_gradient + row * 2 * n;
    float* out = half_gradient + row * n;
    std::fill(out, out + n, 0.0f);
    for (int j = 0; j < 2 * n; ++j) out[half_column(j, n)] += in[j];
  }
}

PlanarMap symmetrize_half_map(const PlanarMap& half) {
  check_even_width(half, "half map");
  PlanarMap full(half.channels, half.height, 2 * half.width);
  symmetrize_half_map(half.values.data(), half.channels, half.height, half.width,
                      full.values.data());
  return full;
}

PlanarMap symmetrize_half_map_adjoint(const PlanarMap& full_gradient) {
  if (full_gradient.width % 4 != 0) {
    throw Error("full map width must be a multiple of 4 (got " +
                std::to_string(full_gradient.width) + ")");
  }
  PlanarMap half(full_gradient.channels, full_gradient.height, full_gradient.width / 2);
  symmetrize_half_map_adjoint(full_gradient.values.data(), half.channels, half.height, half.width,
                              half.values.data());
  return half;
}

void adjust_poles(PlanarMap& map) {
  for (int c = 0; c < map.channels; ++c) {
    average_row(map, c, 0);
    if (map.height > 1) average_row(map, c, map.height - 1);
  }
}

void adjust_poles_adjoint(PlanarMap& gradient) {
  // The map y = mean(x)·1 is symmetric (a projection), so it is its own adjoint.
  adjust_poles(gradient);
}

}  // namespace meshinv
