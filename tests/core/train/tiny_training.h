#pragma once
// A training configuration small enough for unit tests (a 64² texture on the 32² mesh map, a few
// channels per layer, 32² PatchGAN renders, batch 2): milliseconds per iteration.
#include "core/train/training_config.h"

namespace meshinv::test {

inline train::TrainingConfig tiny_training_config(int class_count = 0) {
  train::TrainingConfig config = train::training_config("small", class_count);
  config.generator.latent_dim = 4;
  config.generator.texture_resolution = 64;
  config.generator.widths = {8, 8, 8, 4, 4, 4, 4, 4, 8};
  config.texture_layers = {{5, 1, 4}, {4, 2, 8}, {4, 2, 8}, {4, 2, 8}};
  config.mesh_layers = {{5, 1, 4}, {4, 2, 8}, {4, 2, 8}};
  config.patch_channels = 4;
  config.image_size = 32;
  config.batch_size = 2;
  config.generator.template_rings = 16;
  return config;
}

}  // namespace meshinv::test
