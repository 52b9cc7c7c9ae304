#include "core/evaluation/inception_features.h"

#include <doctest/doctest.h>

#include "core/nn/pooling.h"
#include "core/nn/safetensors.h"
#include "geometry/error.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::evaluation;

TEST_CASE(
    "unit: the Inception input is PyTorch's bilinear resize, align_corners=False, then 2x − 1") {
  // 2 → 4 columns: sources (d + ½)·½ − ½ = −¼ (clamped to 0), ¼, ¾, 1¼ (clamped to the last).
  Image image(2, 1, 3);
  image.at(0, 0, 0) = 0.0f;
  image.at(1, 0, 0) = 1.0f;
  std::vector<float> planes(3 * 4 * 4);
  inception_input(image, 4, planes.data());
  const float expected[] = {0.0f, 0.25f, 0.75f, 1.0f};
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 4; ++x) {
      CHECK(planes[size_t(y * 4 + x)] == doctest::Approx(2 * expected[x] - 1));
      CHECK(planes[size_t(16 + y * 4 + x)] == doctest::Approx(-1.0f));  // green is 0
    }
  }
  // Down-sampling 4 → 2: sources 0.5 and 2.5, halfway between neighbours (no antialiasing).
  Image wide(4, 1, 3);
  for (int x = 0; x < 4; ++x) wide.at(x, 0, 0) = float(x) / 4;
  std::vector<float> small(3 * 2 * 2);
  inception_input(wide, 2, small.data());
  CHECK(small[0] == doctest::Approx(2 * 0.125f - 1));
  CHECK(small[1] == doctest::Approx(2 * 0.625f - 1));
  CHECK_THROWS_AS(inception_input(Image(3, 3, 1), 4, small.data()), Error);
}

TEST_CASE("unit: Inception weights of another architecture or with a missing tensor are refused") {
  test::ScratchFolder scratch;
  nn::Tensor value(1, 1);
  nn::write_safetensors(scratch.file("vgg.safetensors"),
                        {{"architecture", "vgg19_features_relu3_1"}},
                        {{"features.0.bias", {1}, &value}});
  CHECK_THROWS_WITH_AS(InceptionFeatures(scratch.file("vgg.safetensors")),
                       doctest::Contains("not an Inception-v3 feature model"), Error);
  nn::write_safetensors(scratch.file("empty.safetensors"),
                        {{"architecture", kInceptionArchitecture}}, {{"fc.bias", {1}, &value}});
  CHECK_THROWS_WITH_AS(InceptionFeatures(scratch.file("empty.safetensors")),
                       doctest::Contains("Conv2d_1a_3x3.conv.weight"), Error);
  CHECK_THROWS_AS(InceptionFeatures(scratch.file("missing.safetensors")), Error);
  CHECK_THROWS_WITH_AS(InceptionFeatures(scratch.file("empty.safetensors"), 40),
                       doctest::Contains("below the network's minimum"), Error);
}

TEST_CASE("unit: 3 × 3 max pooling with stride 2 and padded 3 × 3 average pooling") {
  nn::Tensor x(1, 1, 5, 5);
  for (int k = 0; k < 25; ++k) x.data()[k] = float((k * 7) % 11);
  nn::Tensor y;
  nn::max_pool(x, 3, 2, y);
  REQUIRE(y.shape() == nn::Shape{1, 1, 2, 2});
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      float best = -1;
      for (int a = 0; a < 3; ++a) {
        for (int b = 0; b < 3; ++b) best = std::max(best, x.at(0, 0, 2 * i + a, 2 * j + b));
      }
      CHECK(y.at(0, 0, i, j) == best);
    }
  }
  nn::padded_average_pool(x, 3, 1, 1, y);
  REQUIRE(y.shape() == nn::Shape{1, 1, 5, 5});
  // A corner window holds 4 of the 9 cells; the padding counts (count_include_pad=True).
  CHECK(y.at(0, 0, 0, 0) ==
        doctest::Approx(
            (x.at(0, 0, 0, 0) + x.at(0, 0, 0, 1) + x.at(0, 0, 1, 0) + x.at(0, 0, 1, 1)) / 9));
  float centre = 0;
  for (int a = 1; a <= 3; ++a) {
    for (int b = 1; b <= 3; ++b) centre += x.at(0, 0, a, b);
  }
  CHECK(y.at(0, 0, 2, 2) == doctest::Approx(centre / 9));
  CHECK_THROWS_AS(nn::max_pool(nn::Tensor(1, 1, 2, 2), 3, 2, y), Error);
}
