#pragma once
// Mask pixels as Chamfer points (mask2proj, method-reference §5): pixel (col, row) with a mask
// value above the threshold becomes x = col/(W/2) − 1, y = −(row/(H/2) − 1), i.e. pixel *corners*
// in NDC with y up, half a pixel off the rasterizer's pixel centres (§11.2). Points are listed in
// row-major pixel order, as torch.where lists them: subsample indices refer to this order.
// Coordinates are computed in float, as the reference does (exact for power-of-two sizes).
#include <Eigen/Core>
#include <vector>

#include "core/loss/loss_options.h"
#include "geometry/image_io.h"

namespace meshinv::loss {

struct MaskPoints {
  Eigen::MatrixX2d positions;  // #P by 2 NDC (x right, y up)
  std::vector<int> pixels;     // #P pixel indices row·W + col
};

// Points of the first channel of `mask` (height × width × ≥1) above `threshold`.
MaskPoints mask_points(const Image& mask, float threshold = kPointMaskThreshold);

// avg_pool2d(mask, factor) ≥ threshold as a 0/1 mask of ⌊H/factor⌋ × ⌊W/factor⌋ (the feature-level
// masks of method-reference §5.3). Throws meshinv::Error for factor < 1 or a mask smaller than one
// cell.
Image pooled_mask(const Image& mask, int factor, float threshold = kFeatureMaskThreshold);

}  // namespace meshinv::loss
