#pragma once
// What `meshinv train --config small|official` trains (method-reference §2, §7): the generator
// configuration, the discriminators' layers, the optimiser and loss settings.
// - official: the reference's cars setting (§2.1, §2.2 for P3D: the 512² texture discriminator
//   d1 and the mesh discriminator d2, weights [2, 1]), PatchGAN ndf 64 at 256², batch 32;
// - small: a 128² texture on the 32² mesh map with narrow layers, trainable in hours on two
//   cores; the PatchGAN at 128².
#include <string>
#include <vector>

#include "core/prior/generator_config.h"
#include "core/train/uv_discriminator.h"

namespace meshinv::train {

// method-reference §7 and §2.3.
inline constexpr float kGeneratorLearningRate = 1e-4f;
inline constexpr float kDiscriminatorLearningRate = 4e-4f;
inline constexpr float kAdamBeta1 = 0.0f, kAdamBeta2 = 0.9f;
inline constexpr int kDiscriminatorStepsPerGeneratorStep = 2;
inline constexpr float kPatchGanWeight = 0.2f;
inline constexpr float kFlatnessWeight = 1e-4f;
inline constexpr float kSampleTruncation = 0.75f;  // P3D class models (§7)

struct TrainingConfig {
  std::string name;
  prior::GeneratorConfig generator;
  std::vector<UvLayer> texture_layers;  // the texture discriminator on the full-size texture
  std::vector<UvLayer> mesh_layers;     // the mesh discriminator on the 32² maps
  int patch_channels = 64;              // PatchGAN ndf
  int image_size = 256;                 // PatchGAN renders and real photos
  int batch_size = 32;
  float generator_learning_rate = kGeneratorLearningRate;
  float discriminator_learning_rate = kDiscriminatorLearningRate;
  int discriminator_steps = kDiscriminatorStepsPerGeneratorStep;
  float patch_weight = kPatchGanWeight;
  float flatness_weight = kFlatnessWeight;

  // Weights of the texture and the mesh discriminator in the averaged UV loss: [2, 1]/3 for a
  // texture of 512² or more (the reference's two-discriminator case, §2.2), else [1, 1]/2.
  float texture_discriminator_weight() const;
  float mesh_discriminator_weight() const { return 1.0f - texture_discriminator_weight(); }
};

// "small" or "official", conditional on `class_count` classes (0 or 1: unconditional). Throws
// meshinv::Error listing the names for another.
TrainingConfig training_config(const std::string& name, int class_count);

}  // namespace meshinv::train
