#include "core/loss/mask_points.h"

#include <string>

#include "geometry/error.h"

namespace meshinv::loss {

MaskPoints mask_points(const Image& mask, float threshold) {
  MaskPoints points;
  const int w = mask.width, h = mask.height;
  for (int row = 0; row < h; ++row) {
    for (int col = 0; col < w; ++col) {
      if (mask.at(col, row, 0) > threshold) points.pixels.push_back(row * w + col);
    }
  }
  points.positions.resize(Eigen::Index(points.pixels.size()), 2);
  // In float, as the reference computes indices / (W/2) − 1: for sizes that are not powers of two
  // the coordinates are float-rounded there, and the Chamfer argmin is sensitive to that.
  const float half_w = float(w / 2.0), half_h = float(h / 2.0);
  for (size_t i = 0; i < points.pixels.size(); ++i) {
    const int row = points.pixels[i] / w, col = points.pixels[i] % w;
    points.positions(Eigen::Index(i), 0) = float(col) / half_w - 1.0f;
    points.positions(Eigen::Index(i), 1) = -(float(row) / half_h - 1.0f);
  }
  return points;
}

Image pooled_mask(const Image& mask, int factor, float threshold) {
  if (factor < 1)
    throw Error("pooled mask: the pooling factor must be >= 1, not " + std::to_string(factor));
  const int w = mask.width / factor, h = mask.height / factor;
  if (w < 1 || h < 1) {
    throw Error("pooled mask: a " + std::to_string(mask.width) + "x" + std::to_string(mask.height) +
                " mask is smaller than one " + std::to_string(factor) + "x" +
                std::to_string(factor) + " cell");
  }
  Image pooled(w, h, 1);
  // Float sums in PyTorch's order would not be bit-exact anyway; double makes the ≥ test exact for
  // 0/1 masks.
  const double cell = double(factor) * factor;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      double sum = 0;
      for (int dy = 0; dy < factor; ++dy) {
        for (int dx = 0; dx < factor; ++dx) sum += mask.at(x * factor + dx, y * factor + dy, 0);
      }
      pooled.at(x, y, 0) = sum / cell >= threshold ? 1.0f : 0.0f;
    }
  }
  return pooled;
}

}  // namespace meshinv::loss
