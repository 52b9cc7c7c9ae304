#include "core/loss/loss_options.h"

#include <doctest/doctest.h>

#include "geometry/error.h"

using namespace meshinv;
using namespace meshinv::loss;

TEST_CASE("loss options: the defaults are the reference code's") {
  const LossOptions o;
  CHECK(o.chamfer_mask.enabled);
  CHECK(o.chamfer_mask.weight == 10.0);
  CHECK(o.chamfer_texture_pixel.enabled);
  CHECK(o.chamfer_texture_pixel.weight == 1.0);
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
  o.chamfer_texture.spatial_threshold = -0.1;
  CHECK_THROWS_AS(validate(o), Error);
}
