#pragma once
// The generator tests' small architecture: 8² mesh map, 128² texture, a few channels per block,
// milliseconds per forward.
#include "core/prior/generator_config.h"

namespace meshinv::test {

inline prior::GeneratorConfig small_generator_config(int class_count) {
  prior::GeneratorConfig config;
  config.latent_dim = 6;
  config.class_count = class_count;
  config.mesh_resolution = 8;
  config.texture_resolution = 128;
  config.widths = {8, 8, 6, 6, 4, 4, 4, 3, 5};
  return config;
}

}  // namespace meshinv::test
