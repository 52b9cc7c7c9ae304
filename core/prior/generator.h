#pragma once
// The ConvMesh generator (method-reference §2.1): (z, class) → a textured-mesh pair of UV maps.
//
//   w = cat(z, Embedding(class))                                       N × code_dim
//   fc → view                                                          widths[0] × H0 × W0
//   blk1 ↑ blk2 ↑                                      shared trunk    widths[2] × M × M/2
//   texture: blk3a ↑ blk3b ↑ blk4 ↑ blk5 ↑ blk6, LeakyReLU, conv5×5 (bias), tanh, symmetrize
//   mesh:    blk3_mesh, LeakyReLU, conv5×5 (bias, zero-initialised), adjust_poles, symmetrize
// (↑: nearest ×2; every block conditioned on w through its CBNs; M = mesh resolution. Models
// with a texture smaller than 16·M upsample in only the first texture blocks.)
//
// Forward for a batch, vector–Jacobian products to z (inversion) and to the weights (training).
// The object keeps every activation and buffer between calls: build it once per model.
#include <cstdint>
#include <optional>
#include <vector>

#include "core/nn/conv2d.h"
#include "core/nn/embedding.h"
#include "core/nn/linear.h"
#include "core/nn/state_dict.h"
#include "core/prior/generator_config.h"
#include "core/prior/res_block_up.h"

namespace meshinv::prior {

struct GeneratorOutput {
  nn::Tensor texture;   // N × 3 × T × T, tanh output in (−1, 1), RGB, symmetric in u
  nn::Tensor mesh_map;  // N × 3 × M × M displacement coefficients (normal, tangent, bitangent)
};

class Generator {
 public:
  // All weights zero; load_generator() or initialize_weights() fills them.
  explicit Generator(const GeneratorConfig& config);

  // z: N × latent_dim (N × latent × 1 × 1), classes: N indices (ignored, and may be empty, for
  // an unconditional model). Throws meshinv::Error for a wrong z size or class out of range.
  // The returned maps live in this object until the next forward.
  const GeneratorOutput& forward(const nn::Tensor& z, const std::vector<int64_t>& classes);
  // The mesh map alone (N × 3 × M × M, as forward's): the shared trunk and the mesh head, not
  // the texture branch, which holds nearly all of the work (a cheap shape for candidate
  // screening). backward() needs a forward() afterwards: this leaves the texture stale.
  const nn::Tensor& forward_mesh(const nn::Tensor& z, const std::vector<int64_t>& classes);

  // Vector–Jacobian product for the last forward: given dL/dtexture and dL/dmesh_map (either
  // may be an empty tensor, meaning zero), writes dL/dz into *z_gradient (skipped when null)
  // and, with `weight_gradients`, adds dL/dθ to every parameter's gradient.
  void backward(const nn::Tensor& texture_gradient, const nn::Tensor& mesh_gradient,
                nn::Tensor* z_gradient, bool weight_gradients);

  // Training: batch statistics in every CBN (and running-statistics updates); inference:
  // running statistics (the default).
  void set_training(bool training);
  // The number format of the block convolutions' products (core/nn/precision.h): fp32 until set.
  // The heads, the fc map and everything outside the products stay fp32.
  void set_precision(nn::Precision precision);
  nn::Precision precision() const { return precision_; }
  // PyTorch's default initialisation (uniform ±1/√fan_in for Linear and Conv2d weights and
  // biases, N(0, 1) for the embedding), except conv_mesh, which is zero (method-reference §2.1).
  void initialize_weights(uint32_t seed);

  const GeneratorConfig& config() const { return config_; }
  std::vector<nn::Parameter*> parameters();
  // The batch norms of every CBN (the only layers that mix the samples of a batch).
  std::vector<nn::BatchNorm*> batch_norms();
  // The block convolutions the reference spectral-normalises (20 in the official model, §9):
  // training keeps W_orig, u, v for them (core/train) and folds W_orig/σ into their weights.
  std::vector<nn::Conv2d*> spectral_normalized_convolutions();
  // Every stored tensor in the reference's state-dict order, spectral norms folded.
  std::vector<nn::StateEntry> state();
  int64_t parameter_count();
  // Multiply-adds ×2 of the convolutions and linear layers for one sample's forward.
  double forward_flops_per_sample();

 private:
  std::vector<ResBlockUp*> texture_blocks();
  // code, fc, blk1 ↑ blk2 ↑: the input of both branches, in block_up_[1].
  void forward_trunk(const nn::Tensor& z, const std::vector<int64_t>& classes);
  void forward_mesh_head();

  GeneratorConfig config_;
  nn::Precision precision_ = nn::Precision::fp32;
  std::optional<nn::Embedding> emb_class_;
  nn::Linear fc_;
  ResBlockUp blk1_, blk2_, blk3a_, blk3b_, blk4_, blk5_, blk6_, blk3_mesh_;
  nn::Conv2d conv_final_, conv_mesh_;

  // Activations: block outputs before and after upsampling, per stage.
  nn::Tensor embedding_, code_, fc_out_;
  std::vector<nn::Tensor> block_out_, block_up_;  // index: blk1, blk2, blk3a, blk3b, blk4, blk5
  nn::Tensor blk6_out_, texture_half_, mesh_trunk_, mesh_half_;
  GeneratorOutput output_;
  bool texture_current_ = false;  // output_.texture belongs to the last forward's z
  // Gradients.
  nn::Tensor code_gradient_, gradient_a_, gradient_b_, trunk_gradient_;
};

}  // namespace meshinv::prior
