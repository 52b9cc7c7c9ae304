#include "core/loss/loss_options.h"

#include <cmath>
#include <string>

#include "geometry/error.h"

namespace meshinv::loss {

namespace {

void check_weight(const LossTerm& term, const char* name) {
  if (!std::isfinite(term.weight) || term.weight < 0) {
    throw Error(std::string("loss option ") + name + ": the weight must be finite and >= 0, not " +
                std::to_string(term.weight));
  }
}

}  // namespace

void validate(const LossOptions& options) {
  check_weight(options.chamfer_mask, "chamfer_mask");
  check_weight(options.chamfer_texture_pixel, "chamfer_texture_pixel");
  check_weight(options.chamfer_texture_feature, "chamfer_texture_feature");
  check_weight(options.latent, "latent");
  check_weight(options.smoothness, "smoothness");
  check_weight(options.iou_mask, "iou_mask");
  check_weight(options.l1_mask, "l1_mask");
  check_weight(options.l1_texture, "l1_texture");
  const ChamferTextureSettings& s = options.chamfer_texture;
  if (s.resolution < 1) {
    throw Error("loss option chamfer_texture.resolution: must be >= 1, not " +
                std::to_string(s.resolution));
  }
  if (!(s.spatial_threshold >= 0) || !(s.spatial_slope >= 0) || !(s.attribute_offset >= 0) ||
      !std::isfinite(s.spatial_threshold + s.spatial_slope + s.attribute_offset)) {
    throw Error(
        "loss option chamfer_texture: spatial_threshold, spatial_slope and "
        "attribute_offset must be finite and >= 0");
  }
  if (s.threads < 0) throw Error("loss option chamfer_texture.threads: must be >= 0");
}

}  // namespace meshinv::loss
