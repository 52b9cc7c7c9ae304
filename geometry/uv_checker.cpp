#include "geometry/uv_checker.h"

#include <cmath>

namespace meshinv {
namespace {

constexpr int kCells = 16;

// Fully saturated colour of hue h ∈ [0, 1).
void hue_to_rgb(float h, float* rgb) {
  for (int c = 0; c < 3; ++c) {
    const float k = std::fmod(6.0f * h + 4.0f - 2.0f * float(c) + 6.0f, 6.0f);
    rgb[c] = 1.0f - std::fmax(0.0f, std::fmin(std::fmin(k, 4.0f - k), 1.0f));
  }
}

}  // namespace

Image make_uv_checker(int size) {
  Image image(size, size, 3);
  for (int y = 0; y < size; ++y) {
    const float v = 1.0f - (float(y) + 0.5f) / float(size);  // row 0 is v = 1 (north)
    for (int x = 0; x < size; ++x) {
      const float u = (float(x) + 0.5f) / float(size);
      float rgb[3];
      hue_to_rgb(u, rgb);
      const bool dark_cell = (int(u * kCells) + int(v * kCells)) % 2 == 0;
      const float brightness = (0.35f + 0.65f * v) * (dark_cell ? 0.6f : 1.0f);
      for (int c = 0; c < 3; ++c) image.at(x, y, c) = brightness * (0.25f + 0.75f * rgb[c]);
    }
  }
  return image;
}

}  // namespace meshinv
