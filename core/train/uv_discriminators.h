#pragma once
// The UV-space discriminators of a training configuration (method-reference §2.2) and how they
// read a batch: the texture discriminator sees cat(texture·α, α) at the texture's size, the mesh
// discriminator avgpool(cat(texture·α, α)) at the mesh map's size with the mesh map appended;
// each output cell is weighted by the α average-pooled to the output's size. For generated
// samples α is the *real* sample's visibility (CM run_generation.py:498,508).
#include <array>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "core/train/training_config.h"
#include "core/train/uv_discriminator.h"

namespace meshinv::train {

inline constexpr int kTextureAlphaChannels = 4;  // RGB·α, α

class UvDiscriminators {
 public:
  UvDiscriminators(const TrainingConfig& config, int class_count, std::mt19937& rng);

  // textured: N × 4 × T × T (texture·α ‖ α), mesh_map: N × 3 × M × M. Runs both
  // discriminators (in training, one power iteration each first) and computes their masks.
  void forward(const nn::Tensor& textured, const nn::Tensor& mesh_map,
               const std::vector<int64_t>& classes, bool training);
  static constexpr int kCount = 2;  // 0: texture, 1: mesh
  const nn::Tensor& output(int k) const { return *outputs_[size_t(k)]; }
  const nn::Tensor& mask(int k) const { return masks_[size_t(k)]; }
  float weight(int k) const { return weights_[size_t(k)]; }
  // For the output gradients (one per discriminator): writes the gradients w.r.t. the inputs
  // into *textured_gradient and *mesh_gradient (skipped when null), adds the weight gradients
  // with `weight_gradients`.
  void backward(const std::array<nn::Tensor, kCount>& output_gradients,
                nn::Tensor* textured_gradient, nn::Tensor* mesh_gradient, bool weight_gradients);

  std::vector<nn::Parameter*> parameters();
  std::vector<nn::StateEntry> state();
  int64_t parameter_count();
  UvDiscriminator& texture_discriminator() { return *texture_; }
  UvDiscriminator& mesh_discriminator() { return *mesh_; }

 private:
  std::unique_ptr<UvDiscriminator> texture_, mesh_;
  std::array<float, kCount> weights_;
  std::array<const nn::Tensor*, kCount> outputs_{};
  std::array<nn::Tensor, kCount> masks_;
  int mesh_pool_ = 1;
  nn::Tensor alpha_, pooled_, mesh_input_, gradient_, pooled_gradient_;
};

}  // namespace meshinv::train
