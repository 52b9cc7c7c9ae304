#pragma once
// The generator as the GAN trains it (method-reference §2.1, §7): its block convolutions carry
// spectral norms with power iteration (SpectralNormBinding), its CBNs use batch statistics, and
// its full float state (W_orig, u, v, running statistics, every other weight) is what the EMA
// averages and the checkpoints store.
#include <cstdint>
#include <memory>
#include <vector>

#include "core/prior/generator.h"
#include "core/train/spectral_norm_binding.h"

namespace meshinv::train {

class TrainableGenerator {
 public:
  // Takes the generator's current weights as W_orig; `seed` draws the initial u, v.
  TrainableGenerator(std::unique_ptr<prior::Generator> generator, uint32_t seed);

  // Folds W_orig/σ into the block convolutions (after a power iteration when `training`), sets
  // the CBNs' mode and runs the generator.
  const prior::GeneratorOutput& forward(const nn::Tensor& z, const std::vector<int64_t>& classes,
                                        bool training);
  // Weight gradients of the last forward for the output gradients (either may be empty), on
  // the trainable parameters().
  void backward(const nn::Tensor& texture_gradient, const nn::Tensor& mesh_gradient);
  // Folds the stored u, v (no power iteration), for inference and for saving the model.
  void fold();

  // What Adam updates: every generator parameter, W_orig in place of a normalised weight.
  std::vector<nn::Parameter*> parameters();
  // Every float tensor of the training state, the generator's state-dict order with each
  // normalised weight replaced by its weight_orig, weight_u, weight_v.
  std::vector<nn::StateEntry> state();

  prior::Generator& generator() { return *generator_; }

 private:
  std::unique_ptr<prior::Generator> generator_;
  std::vector<SpectralNormBinding> bindings_;
};

}  // namespace meshinv::train
