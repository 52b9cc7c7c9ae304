#pragma once
// The in-memory image of meshinv (file I/O in image_io.h). C++14-clean: the MeshLab plugin's
// facade includes it through texture_projection.h.
#include <cstddef>
#include <vector>

namespace meshinv {

// Row-major, channel-interleaved float pixels; 8/16-bit files are scaled to [0, 1].
struct Image {
  int width = 0, height = 0, channels = 0;
  std::vector<float> pixels;  // height·width·channels

  Image() = default;
  Image(int w, int h, int c) : width(w), height(h), channels(c), pixels(size_t(w) * h * c, 0.0f) {}
  float& at(int x, int y, int c) { return pixels[(size_t(y) * width + x) * channels + c]; }
  float at(int x, int y, int c) const { return pixels[(size_t(y) * width + x) * channels + c]; }
};

}  // namespace meshinv
