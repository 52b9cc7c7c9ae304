#include "core/reconstruction/photo_texture_fill.h"

#include <algorithm>
#include <vector>

namespace meshinv::reconstruction {
namespace {

constexpr float kStraight = 3, kDiagonal = 4;  // the 3-4 chamfer weights, in thirds of a texel

int wrap(int column, int width) { return column < 0 ? column + width : column % width; }

}  // namespace

std::vector<float> distance_to_outside(const std::vector<unsigned char>& inside, int width,
                                       int height, float cap) {
  const float far = 3 * cap;
  std::vector<float> d(inside.size());
  for (size_t i = 0; i < inside.size(); ++i) d[i] = inside[i] ? far : 0.0f;
  auto relax = [&](int col, int row, int dc, int dr, float step) {
    const int r = row + dr;
    if (r < 0 || r >= height) return;
    float& here = d[size_t(row) * width + col];
    here = std::min(here, d[size_t(r) * width + wrap(col + dc, width)] + step);
  };
  // Forward and backward raster passes; twice, so that distances also travel across the u wrap.
  for (int round = 0; round < 2; ++round) {
    for (int row = 0; row < height; ++row) {
      for (int col = 0; col < width; ++col) {
        relax(col, row, -1, 0, kStraight);
        relax(col, row, -1, -1, kDiagonal);
        relax(col, row, 0, -1, kStraight);
        relax(col, row, 1, -1, kDiagonal);
      }
    }
    for (int row = height - 1; row >= 0; --row) {
      for (int col = width - 1; col >= 0; --col) {
        relax(col, row, 1, 0, kStraight);
        relax(col, row, 1, 1, kDiagonal);
        relax(col, row, 0, 1, kStraight);
        relax(col, row, -1, 1, kDiagonal);
      }
    }
  }
  for (float& value : d) value = std::min(value / kStraight, cap);
  return d;
}

void dilate_into_unknown(PlanarMap& texture, std::vector<unsigned char> known) {
  const int width = texture.width, height = texture.height;
  if (std::find(known.begin(), known.end(), 1) == known.end()) return;
  std::vector<int> ring;
  std::vector<float> sum(size_t(texture.channels));
  do {
    ring.clear();
    for (int row = 0; row < height; ++row) {
      for (int col = 0; col < width; ++col) {
        if (known[size_t(row) * width + col]) continue;
        std::fill(sum.begin(), sum.end(), 0.0f);
        int count = 0;
        for (int dr = -1; dr <= 1; ++dr) {
          for (int dc = -1; dc <= 1; ++dc) {
            const int r = row + dr, c = wrap(col + dc, width);
            if (r < 0 || r >= height || !known[size_t(r) * width + c]) continue;
            for (int ch = 0; ch < texture.channels; ++ch) sum[size_t(ch)] += texture.at(ch, r, c);
            ++count;
          }
        }
        if (count == 0) continue;
        for (int ch = 0; ch < texture.channels; ++ch) {
          texture.at(ch, row, col) = sum[size_t(ch)] / float(count);
        }
        ring.push_back(row * width + col);
      }
    }
    // The ring becomes known only after the pass, so each ring averages the one before it.
    for (const int texel : ring) known[size_t(texel)] = 1;
  } while (!ring.empty());
}

}  // namespace meshinv::reconstruction
