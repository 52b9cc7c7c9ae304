#include "core/train/trainable_generator.h"

#include <random>
#include <set>

namespace meshinv::train {

TrainableGenerator::TrainableGenerator(std::unique_ptr<prior::Generator> generator, uint32_t seed)
    : generator_(std::move(generator)) {
  std::mt19937 rng(seed);
  const std::vector<nn::Conv2d*> convolutions = generator_->spectral_normalized_convolutions();
  bindings_.reserve(convolutions.size());
  for (nn::Conv2d* conv : convolutions) bindings_.emplace_back(*conv, rng);
}

const prior::GeneratorOutput& TrainableGenerator::forward(const nn::Tensor& z,
                                                          const std::vector<int64_t>& classes,
                                                          bool training) {
  for (SpectralNormBinding& binding : bindings_) binding.prepare(training);
  generator_->set_training(training);
  return generator_->forward(z, classes);
}

void TrainableGenerator::backward(const nn::Tensor& texture_gradient,
                                  const nn::Tensor& mesh_gradient) {
  generator_->backward(texture_gradient, mesh_gradient, nullptr, true);
  for (SpectralNormBinding& binding : bindings_) binding.collect_gradient();
}

void TrainableGenerator::fold() {
  for (SpectralNormBinding& binding : bindings_) binding.prepare(false);
  generator_->set_training(false);
}

std::vector<nn::Parameter*> TrainableGenerator::parameters() {
  std::set<const nn::Parameter*> normalised;
  for (SpectralNormBinding& binding : bindings_) normalised.insert(&binding.conv().weight);
  std::vector<nn::Parameter*> result;
  for (nn::Parameter* p : generator_->parameters()) {
    if (!normalised.count(p)) result.push_back(p);
  }
  for (SpectralNormBinding& binding : bindings_) result.push_back(&binding.weight_orig());
  return result;
}

std::vector<nn::StateEntry> TrainableGenerator::state() {
  std::vector<nn::StateEntry> result;
  for (const nn::StateEntry& entry : generator_->state()) {
    SpectralNormBinding* owner = nullptr;
    for (SpectralNormBinding& binding : bindings_) {
      if (entry.tensor == &binding.conv().weight.value) owner = &binding;
    }
    if (owner) {
      owner->append_state(result);
    } else {
      result.push_back(entry);
    }
  }
  return result;
}

}  // namespace meshinv::train
