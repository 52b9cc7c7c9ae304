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

void select_mask_loss(LossOptions& options, MaskLoss loss, double weight) {
  options.chamfer_mask = {loss == MaskLoss::chamfer, weight};
  options.iou_mask = {loss == MaskLoss::iou, weight};
  options.l1_mask = {loss == MaskLoss::l1, weight};
}

void select_texture_loss(LossOptions& options, TextureLoss loss, double weight) {
  options.chamfer_texture_pixel = {loss == TextureLoss::chamfer, weight};
  options.l1_texture = {loss == TextureLoss::l1, weight};
}

MaskLoss parse_mask_loss(const std::string& text) {
  if (text == "chamfer") return MaskLoss::chamfer;
  if (text == "iou") return MaskLoss::iou;
  if (text == "l1") return MaskLoss::l1;
  throw Error("mask loss must be chamfer, iou or l1, not '" + text + "'");
}

TextureLoss parse_texture_loss(const std::string& text) {
  if (text == "chamfer") return TextureLoss::chamfer;
  if (text == "l1") return TextureLoss::l1;
  throw Error("texture loss must be chamfer or l1, not '" + text + "'");
}

const char* to_string(MaskLoss loss) {
  switch (loss) {
    case MaskLoss::chamfer:
      return "chamfer";
    case MaskLoss::iou:
      return "iou";
    case MaskLoss::l1:
      return "l1";
  }
  return "";
}

const char* to_string(TextureLoss loss) { return loss == TextureLoss::chamfer ? "chamfer" : "l1"; }

void validate(const LossOptions& options) {
  check_weight(options.chamfer_mask, "chamfer_mask");
  check_weight(options.chamfer_texture_pixel, "chamfer_texture_pixel");
  check_weight(options.chamfer_texture_pixel_reverse, "chamfer_texture_pixel_reverse");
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
