#pragma once
// The per-term values of an inversion objective (method-reference §5), as reports and loss curves
// record them.

namespace meshinv::inversion {

// Unweighted values of the terms, and the weighted total of those that are on.
struct LossTerms {
  double total = 0;
  double chamfer_mask = 0, chamfer_texture_pixel = 0, latent = 0, smoothness = 0;
  double chamfer_texture_pixel_reverse = 0;          // photo → render, 0 when off
  double chamfer_texture_feature = 0;                // 0 without VGG weights
  double iou_mask = 0, l1_mask = 0, l1_texture = 0;  // the baselines, 0 when off
  double residual = 0;  // the shape refinement's mean squared residual (0 outside it)
};

}  // namespace meshinv::inversion
