#include "core/train/training_config.h"

#include "geometry/error.h"

namespace meshinv::train {
namespace {

constexpr int kStrideFirstTexture = 512;  // the reference's texture D starts strided from 512²

}  // namespace

float TrainingConfig::texture_discriminator_weight() const {
  return generator.texture_resolution >= kStrideFirstTexture ? 2.0f / 3.0f : 0.5f;
}

TrainingConfig training_config(const std::string& name, int class_count) {
  TrainingConfig config;
  config.name = name;
  config.generator.class_count = class_count > 1 ? class_count : 0;
  config.generator.mesh_resolution = 32;
  config.generator.template_rings = prior::kCarTemplateRings;
  // The pseudo-ground truth is in the datasets' canonical frame (docs/datasets.md): up +z,
  // front +y; the model file records it for the output frames of `reconstruct --frame`.
  config.generator.axes = prior::ModelAxes{};
  if (name == "official") {
    config.generator.latent_dim = 64;
    config.generator.texture_resolution = 512;
    // d1 of method-reference §2.2: four stride-2 4×4 layers from the 512² texture.
    config.texture_layers = {{4, 2, 64}, {4, 2, 128}, {4, 2, 256}, {4, 2, 512}};
    config.mesh_layers = {{5, 1, 64}, {4, 2, 128}, {4, 2, 256}};
    config.patch_channels = 64;
    config.image_size = 256;
    config.batch_size = 32;
  } else if (name == "small") {
    config.generator.latent_dim = 32;
    config.generator.texture_resolution = 128;
    config.generator.widths = {128, 128, 64, 64, 32, 32, 32, 32, 32};
    // d3's layout of §2.2 (a 5×5 layer, then three stride-2 layers) on the 128² texture.
    config.texture_layers = {{5, 1, 32}, {4, 2, 64}, {4, 2, 128}, {4, 2, 128}};
    config.mesh_layers = {{5, 1, 32}, {4, 2, 64}, {4, 2, 128}};
    config.patch_channels = 16;
    config.image_size = 128;
    config.batch_size = 8;
  } else {
    throw Error("unknown training configuration \"" + name + "\" (valid: small, official)");
  }
  config.generator.validate("training configuration " + name);
  return config;
}

}  // namespace meshinv::train
