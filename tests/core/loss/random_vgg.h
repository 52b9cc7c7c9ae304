#pragma once
// VGG feature models with random weights for the tests of the feature-level term: in memory, and
// written as the file tools/convert_vgg.py would write (the objective and the CLI read files).
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/loss/vgg_features.h"
#include "core/nn/state_dict.h"

namespace meshinv::test {

// He-scaled random weights (activations stay O(1) through the five layers); biases zero, so that
// the network is positively homogeneous in its input, or uniform in ±0.1.
inline void randomise_vgg(loss::VggFeatures& vgg, std::mt19937& rng, bool biases = false) {
  std::uniform_real_distribution<float> bias(-0.1f, 0.1f);
  for (nn::Conv2d& conv : vgg.convolutions()) {
    std::normal_distribution<float> weight(0.0f, std::sqrt(2.0f / (9.0f * conv.in_channels())));
    for (float& v : conv.weight.value.flat()) v = weight(rng);
    conv.bias.value.set_zero();
    if (biases) {
      for (float& v : conv.bias.value.flat()) v = bias(rng);
    }
  }
}

// The first `count` convolutions' state entries under torchvision's names (features.N).
inline std::vector<nn::StateEntry> vgg_state_entries(loss::VggFeatures& vgg, size_t count = 5) {
  const int index[] = {0, 2, 5, 7, 10};
  std::vector<nn::StateEntry> entries;
  for (size_t k = 0; k < count; ++k) {
    nn::Conv2d& conv = vgg.convolutions()[k];
    const std::string prefix = "features." + std::to_string(index[k]);
    entries.push_back(
        {prefix + ".weight", &conv.weight.value, {conv.out_channels(), conv.in_channels(), 3, 3}});
    entries.push_back({prefix + ".bias", &conv.bias.value, {conv.out_channels()}});
  }
  return entries;
}

// Writes a random VGG feature model (with biases) to `path`.
inline void write_random_vgg(const std::string& path, uint32_t seed) {
  std::mt19937 rng(seed);
  loss::VggFeatures vgg;
  randomise_vgg(vgg, rng, true);
  nn::write_state(path, {{"architecture", loss::kVggArchitecture}}, vgg_state_entries(vgg));
}

}  // namespace meshinv::test
