#include "core/train/uv_discriminators.h"

#include "core/nn/pooling.h"
#include "geometry/error.h"

namespace meshinv::train {
namespace {

constexpr int kMeshChannels = 3;

// Channel `c` of every sample, as N × 1 × H × W.
void channel(const nn::Tensor& x, int c, nn::Tensor& out) {
  out.resize(x.n(), 1, x.h(), x.w());
  for (int b = 0; b < x.n(); ++b) {
    std::copy(x.plane(b, c), x.plane(b, c) + x.plane_size(), out.plane(b, 0));
  }
}

// The α weights of an output map: α average-pooled to the output's size.
void output_mask(const nn::Tensor& alpha, const nn::Tensor& output, nn::Tensor& mask) {
  if (alpha.h() % output.h() != 0) {
    throw Error("UV discriminator output " + output.shape().to_string() +
                " does not divide the texture " + alpha.shape().to_string());
  }
  nn::average_pool(alpha, alpha.h() / output.h(), mask);
}

}  // namespace

UvDiscriminators::UvDiscriminators(const TrainingConfig& config, int class_count, std::mt19937& rng)
    : texture_(std::make_unique<UvDiscriminator>("texture_d", kTextureAlphaChannels,
                                                 config.texture_layers, class_count, rng)),
      mesh_(std::make_unique<UvDiscriminator>("mesh_d", kTextureAlphaChannels + kMeshChannels,
                                              config.mesh_layers, class_count, rng)),
      weights_{config.texture_discriminator_weight(), config.mesh_discriminator_weight()} {}

void UvDiscriminators::forward(const nn::Tensor& textured, const nn::Tensor& mesh_map,
                               const std::vector<int64_t>& classes, bool training) {
  if (textured.c() != kTextureAlphaChannels || mesh_map.c() != kMeshChannels ||
      textured.n() != mesh_map.n() || textured.h() % mesh_map.h() != 0) {
    throw Error("UV discriminators: inputs " + textured.shape().to_string() + " and " +
                mesh_map.shape().to_string() + " do not fit");
  }
  outputs_[0] = &texture_->forward(textured, classes, training);
  mesh_pool_ = textured.h() / mesh_map.h();
  nn::average_pool(textured, mesh_pool_, pooled_);
  mesh_input_.resize(mesh_map.n(), kTextureAlphaChannels + kMeshChannels, mesh_map.h(),
                     mesh_map.w());
  for (int b = 0; b < mesh_map.n(); ++b) {
    std::copy(pooled_.sample(b), pooled_.sample(b) + pooled_.sample_size(), mesh_input_.sample(b));
    std::copy(mesh_map.sample(b), mesh_map.sample(b) + mesh_map.sample_size(),
              mesh_input_.sample(b) + pooled_.sample_size());
  }
  outputs_[1] = &mesh_->forward(mesh_input_, classes, training);
  channel(textured, kTextureAlphaChannels - 1, alpha_);
  for (int k = 0; k < kCount; ++k) output_mask(alpha_, *outputs_[size_t(k)], masks_[size_t(k)]);
}

void UvDiscriminators::backward(const std::array<nn::Tensor, kCount>& output_gradients,
                                nn::Tensor* textured_gradient, nn::Tensor* mesh_gradient,
                                bool weight_gradients) {
  const bool inputs = textured_gradient || mesh_gradient;
  texture_->backward(output_gradients[0], textured_gradient, weight_gradients);
  mesh_->backward(output_gradients[1], inputs ? &gradient_ : nullptr, weight_gradients);
  if (!inputs) return;
  const int n = gradient_.n();
  if (textured_gradient) {
    pooled_gradient_.resize(n, kTextureAlphaChannels, gradient_.h(), gradient_.w());
    for (int b = 0; b < n; ++b) {
      std::copy(gradient_.sample(b), gradient_.sample(b) + pooled_gradient_.sample_size(),
                pooled_gradient_.sample(b));
    }
    nn::Tensor upsampled;
    nn::average_pool_backward(pooled_gradient_, mesh_pool_, textured_gradient->shape(), upsampled);
    textured_gradient->flat() += upsampled.flat();
  }
  if (mesh_gradient) {
    mesh_gradient->resize(n, kMeshChannels, gradient_.h(), gradient_.w());
    for (int b = 0; b < n; ++b) {
      const float* source =
          gradient_.sample(b) + Eigen::Index(kTextureAlphaChannels) * gradient_.plane_size();
      std::copy(source, source + mesh_gradient->sample_size(), mesh_gradient->sample(b));
    }
  }
}

std::vector<nn::Parameter*> UvDiscriminators::parameters() {
  std::vector<nn::Parameter*> result = texture_->parameters();
  for (nn::Parameter* p : mesh_->parameters()) result.push_back(p);
  return result;
}

std::vector<nn::StateEntry> UvDiscriminators::state() {
  std::vector<nn::StateEntry> result = texture_->state();
  for (const nn::StateEntry& e : mesh_->state()) result.push_back(e);
  return result;
}

int64_t UvDiscriminators::parameter_count() {
  return texture_->parameter_count() + mesh_->parameter_count();
}

}  // namespace meshinv::train
