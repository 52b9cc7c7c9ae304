#pragma once
// The pixel-level Chamfer texture loss (method-reference §5.2), prediction → target in the
// reference; with our reverse direction (issue 19) also target → prediction, every target colour
// near some rendered colour under the same spatial tolerance:
// - target points: target-mask pixels (> 0.9) at mask2proj positions, with the target image's
//   colour at that pixel;
// - predicted points: rendered-mask pixels (> 0.9) at mask2proj positions, with the rendered image
//   bilinearly sampled there (grid_sample_from_vtx, point_sampling.h), so the gradient reaches the
//   rendered image through the sampling adjoint.
// Images are H × W × 3 in the same value range ([−1, 1] in the inversion: the photo as 2·img − 1,
// the render raw); masks H × W × ≥1.
#include <cstdint>

#include "core/loss/chamfer_texture.h"
#include "core/loss/mask_points.h"
#include "geometry/image_io.h"

namespace meshinv::loss {

// The target side: colours of `image` at the pixels of `mask` above the threshold. Throws
// meshinv::Error when the sizes differ or the image has no 3 channels.
TexturePoints target_pixel_points(const Image& image, const Image& mask);

// Built once per photo; evaluate() once per render.
class ChamferTexturePixel {
 public:
  ChamferTexturePixel(const Image& target_image, const Image& target_mask,
                      const ChamferTextureSettings& settings, std::uint64_t seed);

  // L_pix of the render `rendered` (H × W × 3) with hard mask `rendered_mask` (H × W × ≥1), the
  // directions weighted by `directions` (the reference's: render → photo alone). When `gradient`
  // is not null it is set to d L_pix / d rendered (H × W × 3). Throws meshinv::Error naming the
  // image whose size differs from the target's.
  const ChamferTextureValue& evaluate(const Image& rendered, const Image& rendered_mask,
                                      Image* gradient,
                                      const ChamferDirections& directions = kPredictionToTarget);

  const TexturePoints& target() const { return target_; }
  const TexturePoints& prediction() const { return prediction_; }  // of the last evaluate()

 private:
  int width_, height_;
  TexturePoints target_, prediction_;
  ChamferTexture chamfer_;
};

}  // namespace meshinv::loss
