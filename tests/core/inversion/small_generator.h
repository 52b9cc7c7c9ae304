#pragma once
// A small class-conditional generator for the inversion tests (latent 8, 5 classes, 8² mesh map,
// 128² texture) with random weights, the mesh head included so that z changes the shape (it is
// zero after initialisation): milliseconds per forward. Also used by bench/reconstruction_eval,
// so it needs nothing of doctest.
#include <memory>
#include <random>
#include <string>

#include "core/nn/state_dict.h"
#include "core/prior/generator.h"

namespace meshinv::test {

// Its architecture (bench/inversion_timing times the inversion on it).
inline prior::GeneratorConfig small_inversion_config() {
  prior::GeneratorConfig config;
  config.latent_dim = 8;
  config.class_count = 5;
  config.mesh_resolution = 8;
  config.texture_resolution = 128;
  config.widths = {16, 16, 12, 8, 8, 8, 8, 8, 8};
  return config;
}

inline std::unique_ptr<prior::Generator> small_inversion_generator(uint32_t seed) {
  auto generator = std::make_unique<prior::Generator>(small_inversion_config());
  generator->initialize_weights(seed);
  std::mt19937 rng(seed);
  for (const nn::StateEntry& entry : generator->state()) {
    if (entry.name.find("conv_mesh.weight") == std::string::npos) continue;
    std::normal_distribution<float> normal(0.0f, 0.03f);
    for (float& w : entry.tensor->flat()) w = normal(rng);
  }
  return generator;
}

}  // namespace meshinv::test
