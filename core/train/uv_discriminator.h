#pragma once
// One UV-space discriminator of ConvMesh (method-reference §2.2): the input maps plus 4
// positional channels → spectral-normalised convolutions (bias, circular padding in x, zero in
// y, LeakyReLU 0.2) → a 5×5 convolution to one channel, plus, with classes, the projection term
// Σ_c feature_c · Embedding(class)_c of the last hidden features at each output cell.
// Texture discriminators and the mesh discriminator differ only in their inputs and layers.
//
// The positional channels are the same for every sample, so the first layer runs split: the
// maps' channels per sample, the positional channels' share once for the batch (and its weight
// gradient from the batch's summed output gradient), the same sums in another order.
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "core/nn/conv2d.h"
#include "core/nn/embedding.h"
#include "core/nn/state_dict.h"
#include "core/train/spectral_norm_binding.h"

namespace meshinv::train {

inline constexpr int kPositionalChannels = 4;  // method-reference §2.2
inline constexpr int kOutputKernel = 5;        // the last convolution of every UV discriminator

struct UvLayer {
  int kernel, stride, out_channels;  // 4×4 kernels pad 1, 5×5 pad 2 (method-reference §2.2)
};

// The positional channels of an H × W map (method-reference §2.2): cos(πr/H), sin(πr/H),
// cos(−π + 2πc/W), sin(−π + 2πc/W) for row r and column c. Returns 4 × H × W (n = 1).
nn::Tensor positional_channels(int height, int width);

class UvDiscriminator {
 public:
  // `input_channels`: channels of the maps given to forward() (the positional ones come on
  // top); `class_count` 0: no projection. Weights get PyTorch's default initialisation from
  // `rng` (uniform ±1/√fan_in), then spectral norms are attached (u, v from `rng`).
  UvDiscriminator(const std::string& name, int input_channels, const std::vector<UvLayer>& layers,
                  int class_count, std::mt19937& rng);
  UvDiscriminator(const UvDiscriminator&) = delete;
  UvDiscriminator& operator=(const UvDiscriminator&) = delete;

  // x: N × input_channels × H × W → N × 1 × h × w (cached until the next forward). In training,
  // one power iteration per spectral norm first. classes: N entries when class_count > 0. x must
  // stay alive and unchanged until backward (the first layer reads it there).
  const nn::Tensor& forward(const nn::Tensor& x, const std::vector<int64_t>& classes,
                            bool training);
  // For dL/doutput: writes dL/dx into *x_gradient (skipped when null) and, with
  // `weight_gradients`, adds the parameter gradients (W_orig, biases, embedding).
  void backward(const nn::Tensor& output_gradient, nn::Tensor* x_gradient, bool weight_gradients);

  std::vector<nn::Parameter*> parameters();
  // Every float tensor (W_orig, u, v, biases, embedding), for checkpoints.
  std::vector<nn::StateEntry> state();
  int64_t parameter_count();
  const std::string& name() const { return name_; }

 private:
  // The first layer's W (as the spectral norm left it) and bias into map_conv_ and
  // positional_conv_, and their weight gradients back into the first layer's.
  void split_first_layer();
  void join_first_layer_gradients();

  std::string name_;
  int input_channels_;
  // Hidden layers, then the output layer; the first one holds the first layer's parameters (the
  // spectral norm's W and the bias), which run as map_conv_ and positional_conv_.
  std::vector<std::unique_ptr<nn::Conv2d>> convolutions_;
  std::vector<SpectralNormBinding> norms_;
  std::unique_ptr<nn::Conv2d> map_conv_, positional_conv_;
  std::optional<nn::Embedding> embedding_;
  nn::Tensor positional_, positional_output_, positional_gradient_;
  std::vector<nn::Tensor> activations_;  // per hidden layer, after LeakyReLU
  nn::Tensor output_, class_rows_;
  nn::Tensor gradient_a_, gradient_b_, feature_gradient_;
  std::vector<int64_t> classes_;
};

}  // namespace meshinv::train
