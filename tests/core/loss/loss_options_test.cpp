#include "core/loss/loss_options.h"

#include <doctest/doctest.h>

#include <cmath>

#include "geometry/error.h"

using namespace meshinv;
using namespace meshinv::loss;

TEST_CASE("loss options: the defaults are the reference code's") {
  const LossOptions o;
  CHECK(o.chamfer_mask.enabled);
  CHECK(o.chamfer_mask.weight == 10.0);
  CHECK(o.chamfer_texture_pixel.enabled);
  CHECK(o.chamfer_texture_pixel.weight == 1.0);
  CHECK_FALSE(o.chamfer_texture_pixel_reverse.enabled);  // ours, off
  CHECK(o.chamfer_texture_pixel_reverse.weight == kChamferTexturePixelReverseWeight);
  CHECK(o.chamfer_texture_feature.enabled);
  CHECK(o.chamfer_texture_feature.weight == 0.04);
  CHECK(o.latent.enabled);
  CHECK(o.latent.weight == 0.05);
  CHECK_FALSE(o.smoothness.enabled);
  CHECK(o.smoothness.weight == 5e-5);
  CHECK_FALSE(o.iou_mask.enabled);
  CHECK_FALSE(o.l1_mask.enabled);
  CHECK_FALSE(o.l1_texture.enabled);
  CHECK(o.chamfer_texture.resolution == 8192);
  CHECK(o.chamfer_texture.spatial_offset() == doctest::Approx(0.8976));
  validate(o);
}

TEST_CASE("loss options: bad values are errors naming the option") {
  LossOptions o;
  o.latent.weight = -1;
  CHECK_THROWS_WITH_AS(validate(o), doctest::Contains("latent"), Error);
  o = LossOptions();
  o.chamfer_texture.resolution = 0;
  CHECK_THROWS_WITH_AS(validate(o), doctest::Contains("resolution"), Error);
  o = LossOptions();
  o.chamfer_texture_pixel_reverse.weight = std::nan("");
  CHECK_THROWS_WITH_AS(validate(o), doctest::Contains("chamfer_texture_pixel_reverse"), Error);
  o = LossOptions();
  o.chamfer_texture.spatial_threshold = -0.1;
  CHECK_THROWS_AS(validate(o), Error);
}

TEST_CASE("loss options: selecting an ablation baseline replaces the reference's term") {
  LossOptions o;
  select_mask_loss(o, MaskLoss::iou, 4.0);
  CHECK_FALSE(o.chamfer_mask.enabled);
  CHECK(o.iou_mask.enabled);
  CHECK(o.iou_mask.weight == 4.0);
  CHECK_FALSE(o.l1_mask.enabled);
  select_mask_loss(o, MaskLoss::chamfer, 10.0);
  CHECK(o.chamfer_mask.enabled);
  CHECK_FALSE(o.iou_mask.enabled);
  select_texture_loss(o, TextureLoss::l1, 2.0);
  CHECK_FALSE(o.chamfer_texture_pixel.enabled);
  CHECK(o.l1_texture.enabled);
  CHECK(o.l1_texture.weight == 2.0);
  CHECK(o.chamfer_texture_feature.enabled);  // the feature level is not part of the choice
  for (const MaskLoss loss : {MaskLoss::chamfer, MaskLoss::iou, MaskLoss::l1}) {
    CHECK(parse_mask_loss(to_string(loss)) == loss);
  }
  for (const TextureLoss loss : {TextureLoss::chamfer, TextureLoss::l1}) {
    CHECK(parse_texture_loss(to_string(loss)) == loss);
  }
  CHECK_THROWS_WITH_AS(parse_mask_loss("dice"), doctest::Contains("'dice'"), Error);
  CHECK_THROWS_WITH_AS(parse_texture_loss("iou"), doctest::Contains("chamfer or l1"), Error);
}
