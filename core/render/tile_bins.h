#pragma once
// Faces binned to square screen tiles, so that each pixel only visits the faces that can touch it.
// Bins keep faces in ascending index order (the soft pass's "first knum faces" depends on it).
#include <cstddef>
#include <vector>

namespace meshinv::render {

// A face's footprint in pixels, inclusive; empty when min > max.
struct PixelBox {
  int col_min = 0, col_max = -1, row_min = 0, row_max = -1;
  bool empty() const { return col_min > col_max || row_min > row_max; }
};

// Pixels whose centres lie in the NDC box [x0, x1] × [y0, y1] of a width × height image.
PixelBox pixel_box(float x0, float x1, float y0, float y1, int width, int height);

class TileBins {
 public:
  // Rebuilds the bins for `boxes` (one per face; empty boxes are skipped). Buffers are reused.
  void build(const std::vector<PixelBox>& boxes, int width, int height, int tile_size);

  int tile_size() const { return tile_size_; }
  int tiles_x() const { return tiles_x_; }
  int tiles_y() const { return tiles_y_; }
  int tile_count() const { return tiles_x_ * tiles_y_; }
  // Faces of tile t: faces()[begin(t)] .. faces()[end(t) − 1].
  int begin(int tile) const { return offsets_[size_t(tile)]; }
  int end(int tile) const { return offsets_[size_t(tile) + 1]; }
  const std::vector<int>& faces() const { return faces_; }

 private:
  int tile_size_ = 16, tiles_x_ = 0, tiles_y_ = 0;
  std::vector<int> offsets_, cursor_, faces_;
};

}  // namespace meshinv::render
