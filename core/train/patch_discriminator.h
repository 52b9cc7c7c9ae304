#pragma once
// The image-space PatchGAN of MeshInversion's pre-training (method-reference §2.3): pix2pix's
// 70×70 NLayerDiscriminator, n_layers = 3:
//   C(ndf) k4 s2 p1 → LReLU; C(2ndf) k4 s2 → IN → LReLU; C(4ndf) k4 s2 → IN → LReLU;
//   C(8ndf) k4 s1 → IN → LReLU; C1 k4 s1
// (zero padding 1, biases, InstanceNorm without affine, weights N(0, 0.02), biases 0). A 256²
// input gives 1 × 30 × 30.
#include <array>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "core/nn/conv2d.h"
#include "core/nn/instance_norm.h"
#include "core/nn/state_dict.h"

namespace meshinv::train {

inline constexpr int kPatchLayers = 5;
inline constexpr float kPatchInitStd = 0.02f;  // pix2pix init_weights('normal', 0.02)

class PatchDiscriminator {
 public:
  // `base_channels`: ndf (64 in the reference).
  PatchDiscriminator(const std::string& name, int input_channels, int base_channels,
                     std::mt19937& rng);

  // x: N × input_channels × H × W → N × 1 × h × w (cached until the next forward).
  const nn::Tensor& forward(const nn::Tensor& x);
  // Writes dL/dx into *x_gradient (skipped when null); with `weight_gradients`, adds the
  // parameter gradients.
  void backward(const nn::Tensor& output_gradient, nn::Tensor* x_gradient, bool weight_gradients);

  std::vector<nn::Parameter*> parameters();
  std::vector<nn::StateEntry> state();
  int64_t parameter_count();

 private:
  std::vector<std::unique_ptr<nn::Conv2d>> convolutions_;
  std::array<nn::InstanceNorm, 3> norms_;            // after layers 1, 2, 3
  std::array<nn::Tensor, kPatchLayers> conv_out_;    // per layer, before its norm
  std::array<nn::Tensor, kPatchLayers - 1> active_;  // per hidden layer, after LReLU
  nn::Tensor output_, gradient_a_, gradient_b_;
};

}  // namespace meshinv::train
