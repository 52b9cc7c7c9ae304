#include "core/render/tile_bins.h"

#include <algorithm>
#include <cmath>

namespace meshinv::render {

PixelBox pixel_box(float x0, float x1, float y0, float y1, int width, int height) {
  // Pixel centre (col, row) is at x = (2·col + 1 − W)/W, y = (H − 2·row − 1)/H.
  const float col_lo = std::ceil((x0 * float(width) + float(width) - 1) * 0.5f);
  const float col_hi = std::floor((x1 * float(width) + float(width) - 1) * 0.5f);
  const float row_lo = std::ceil((float(height) - 1 - y1 * float(height)) * 0.5f);
  const float row_hi = std::floor((float(height) - 1 - y0 * float(height)) * 0.5f);
  PixelBox box;
  // Comparisons in float first: far off-screen boxes would overflow an int conversion.
  if (!(col_lo <= col_hi && row_lo <= row_hi) || col_hi < 0 || row_hi < 0 ||
      col_lo > float(width - 1) || row_lo > float(height - 1)) {
    return box;
  }
  box.col_min = std::max(0, int(col_lo));
  box.col_max = std::min(width - 1, int(col_hi));
  box.row_min = std::max(0, int(row_lo));
  box.row_max = std::min(height - 1, int(row_hi));
  return box;
}

void TileBins::build(const std::vector<PixelBox>& boxes, int width, int height, int tile_size) {
  tile_size_ = tile_size;
  tiles_x_ = (width + tile_size - 1) / tile_size;
  tiles_y_ = (height + tile_size - 1) / tile_size;
  offsets_.assign(size_t(tile_count()) + 1, 0);
  for (const PixelBox& box : boxes) {
    if (box.empty()) continue;
    for (int ty = box.row_min / tile_size; ty <= box.row_max / tile_size; ++ty) {
      for (int tx = box.col_min / tile_size; tx <= box.col_max / tile_size; ++tx) {
        ++offsets_[size_t(ty * tiles_x_ + tx) + 1];
      }
    }
  }
  for (size_t t = 1; t < offsets_.size(); ++t) offsets_[t] += offsets_[t - 1];
  faces_.resize(size_t(offsets_.back()));
  cursor_.assign(offsets_.begin(), offsets_.end() - 1);
  for (size_t f = 0; f < boxes.size(); ++f) {
    const PixelBox& box = boxes[f];
    if (box.empty()) continue;
    for (int ty = box.row_min / tile_size; ty <= box.row_max / tile_size; ++ty) {
      for (int tx = box.col_min / tile_size; tx <= box.col_max / tile_size; ++tx) {
        faces_[size_t(cursor_[size_t(ty * tiles_x_ + tx)]++)] = int(f);
      }
    }
  }
}

}  // namespace meshinv::render
