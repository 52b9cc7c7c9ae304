#include "core/loss/vgg_features.h"

#include <doctest/doctest.h>

#include <random>

#include "core/nn/state_dict.h"
#include "geometry/error.h"
#include "tests/core/loss/random_vgg.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::loss;

TEST_CASE("VGG features: image gradient matches central differences") {
  std::mt19937 rng(3);
  VggFeatures vgg;
  test::randomise_vgg(vgg, rng);
  const int size = 12;
  Image image(size, size, 3), mask(size, size, 1);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (float& v : image.pixels) v = u(rng);
  for (int y = 0; y < size; ++y)
    for (int x = 1; x < size - 2; ++x) mask.at(x, y, 0) = 1.0f;
  const PlanarMap upstream = test::random_map(256, size / 4, size / 4, rng);
  const PlanarMap& features = vgg.forward(image, mask);
  CHECK(features.channels == 256);
  CHECK(features.width == 3);
  const Image gradient = vgg.backward(upstream);
  auto loss = [&](const Image& x) {
    const PlanarMap& f = vgg.forward(x, mask);
    return double(f.values.cast<double>().dot(upstream.values.cast<double>()));
  };
  // Central differences along the direction that scales the network input, d = I + 1 − 2·mean
  // (x = (I/2 + 1/2 − mean)/std·M becomes (1 ± t)·x). Without biases, ReLU and max-pooling keep
  // their patterns along it, so the difference quotient is exact for any step and equals the
  // loss (Euler); a per-pixel quotient would cross ReLU kinks or drown in float rounding. The
  // layers' own backward passes have per-element checks in core/nn, the whole chain matches
  // PyTorch's autograd in "parity: vgg19 vs PyTorch".
  const float t = 0.125f;
  Image plus = image, minus = image;
  double predicted = 0;
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      for (int c = 0; c < 3; ++c) {
        const float d = image.at(x, y, c) + 1 - 2 * kImageNetMean[size_t(c)];
        plus.at(x, y, c) += t * d;
        minus.at(x, y, c) -= t * d;
        predicted += double(gradient.at(x, y, c)) * d;
      }
    }
  }
  const double value = loss(image);
  CHECK(std::abs(value) > 1);
  CHECK(predicted == doctest::Approx((loss(plus) - loss(minus)) / (2.0 * t)).epsilon(1e-4));
  CHECK(predicted == doctest::Approx(value).epsilon(1e-4));
  // Outside the mask the image does not matter.
  CHECK(gradient.at(0, 4, 1) == 0.0f);
  CHECK_THROWS_AS(vgg.backward(test::random_map(256, 2, 2, rng)), Error);
  CHECK_THROWS_AS(vgg.forward(image, Image(size, size - 1, 1)), Error);
}

TEST_CASE("VGG features: model files are checked") {
  test::ScratchFolder folder;
  CHECK_THROWS_WITH_AS(VggFeatures(folder.file("missing.safetensors")),
                       doctest::Contains("missing.safetensors"), Error);
  VggFeatures vgg;
  nn::write_state(folder.file("generator.safetensors"), {{"architecture", "convmesh_generator"}},
                  test::vgg_state_entries(vgg, 5));
  CHECK_THROWS_WITH_AS(VggFeatures(folder.file("generator.safetensors")),
                       doctest::Contains("not a VGG-19"), Error);
  nn::write_state(folder.file("short.safetensors"), {{"architecture", kVggArchitecture}},
                  test::vgg_state_entries(vgg, 4));
  CHECK_THROWS_WITH_AS(VggFeatures(folder.file("short.safetensors")),
                       doctest::Contains("features.10"), Error);
  nn::write_state(folder.file("good.safetensors"), {{"architecture", kVggArchitecture}},
                  test::vgg_state_entries(vgg, 5));
  VggFeatures loaded(folder.file("good.safetensors"));
  CHECK(loaded.convolutions()[4].out_channels() == 256);
}
