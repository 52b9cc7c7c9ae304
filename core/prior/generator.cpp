#include "core/prior/generator.h"

#include <cmath>
#include <random>
#include <utility>

#include "core/nn/activations.h"
#include "core/nn/upsample.h"
#include "geometry/error.h"
#include "geometry/half_map.h"

namespace meshinv::prior {
namespace {

constexpr int kMapChannels = 3;  // RGB texture; normal/tangent/bitangent mesh coefficients
constexpr int kHeadKernel = 5;   // conv_final, conv_mesh (method-reference §2.1)

nn::Conv2dOptions head_conv() {
  nn::Conv2dOptions options;
  options.kernel_h = options.kernel_w = kHeadKernel;
  options.pad_h = options.pad_w = kHeadKernel / 2;
  options.mode_w = nn::PaddingMode::replicate;
  return options;
}

// Per sample: the full map of each half map in `half` (N × C × H × W/2), into `full`. Straight
// between the tensors (the texture's are 3 MiB per sample: no per-call maps); the small mesh
// maps average their poles on a copy first.
void symmetrize(const nn::Tensor& half, bool average_poles, nn::Tensor& full) {
  full.resize(half.n(), half.c(), half.h(), 2 * half.w());
  for (int b = 0; b < half.n(); ++b) {
    const float* source = half.sample(b);
    PlanarMap map;
    if (average_poles) {
      map = PlanarMap(half.c(), half.h(), half.w());
      map.values = Eigen::Map<const Eigen::VectorXf>(source, half.sample_size());
      adjust_poles(map);
      source = map.values.data();
    }
    symmetrize_half_map(source, half.c(), half.h(), half.w(), full.sample(b));
  }
}

// Adjoint of symmetrize: the half-map gradient of each full-map gradient.
void symmetrize_adjoint(const nn::Tensor& full, bool average_poles, nn::Tensor& half) {
  half.resize(full.n(), full.c(), full.h(), full.w() / 2);
  for (int b = 0; b < full.n(); ++b) {
    symmetrize_half_map_adjoint(full.sample(b), full.c(), full.h(), half.w(), half.sample(b));
    if (!average_poles) continue;
    PlanarMap gradient(half.c(), half.h(), half.w());
    gradient.values = Eigen::Map<const Eigen::VectorXf>(half.sample(b), half.sample_size());
    adjust_poles_adjoint(gradient);
    Eigen::Map<Eigen::VectorXf>(half.sample(b), half.sample_size()) = gradient.values;
  }
}

void fill_uniform(nn::Tensor& tensor, float bound, std::mt19937& rng) {
  std::uniform_real_distribution<float> uniform(-bound, bound);
  for (Eigen::Index i = 0; i < tensor.size(); ++i) tensor.data()[i] = uniform(rng);
}

}  // namespace

Generator::Generator(const GeneratorConfig& config)
    : config_((config.validate("generator configuration"), config)),
      fc_("fc", config.code_dim(), config.widths[0] * config.base_height() * config.base_width()),
      blk1_("blk1", config.widths[0], config.widths[1], config.code_dim()),
      blk2_("blk2", config.widths[1], config.widths[2], config.code_dim()),
      blk3a_("blk3a", config.widths[2], config.widths[3], config.code_dim()),
      blk3b_("blk3b", config.widths[3], config.widths[4], config.code_dim()),
      blk4_("blk4", config.widths[4], config.widths[5], config.code_dim()),
      blk5_("blk5", config.widths[5], config.widths[6], config.code_dim()),
      blk6_("blk6", config.widths[6], config.widths[7], config.code_dim()),
      blk3_mesh_("blk3_mesh", config.widths[2], config.widths[8], config.code_dim()),
      conv_final_("conv_final", config.widths[7], kMapChannels, head_conv()),
      conv_mesh_("conv_mesh", config.widths[8], kMapChannels, head_conv()),
      block_out_(6),
      block_up_(6) {
  if (config.class_count > 0)
    emb_class_.emplace("emb_class", config.class_count, config.latent_dim);
}

std::vector<ResBlockUp*> Generator::texture_blocks() { return {&blk3a_, &blk3b_, &blk4_, &blk5_}; }

std::vector<nn::Conv2d*> Generator::spectral_normalized_convolutions() {
  std::vector<nn::Conv2d*> result;
  for (ResBlockUp* block :
       {&blk1_, &blk2_, &blk3a_, &blk3b_, &blk4_, &blk5_, &blk6_, &blk3_mesh_}) {
    for (nn::Conv2d* conv : block->convolutions()) result.push_back(conv);
  }
  return result;
}

void Generator::forward_trunk(const nn::Tensor& z, const std::vector<int64_t>& classes) {
  const int n = z.n();
  if (n < 1 || z.sample_size() != config_.latent_dim) {
    throw Error("generator: z must be N × " + std::to_string(config_.latent_dim) + ", got " +
                z.shape().to_string());
  }
  code_.resize(n, config_.code_dim());
  code_.rows().leftCols(config_.latent_dim) = z.rows();
  if (emb_class_) {
    if (classes.size() != size_t(n)) {
      throw Error("generator: " + std::to_string(classes.size()) + " class labels for " +
                  std::to_string(n) + " latent codes");
    }
    emb_class_->forward(classes, embedding_);
    code_.rows().rightCols(config_.latent_dim) = embedding_.rows();
  }
  fc_.forward(code_, fc_out_);
  fc_out_.resize(n, config_.widths[0], config_.base_height(), config_.base_width());

  blk1_.forward(fc_out_, code_, block_out_[0]);
  nn::upsample_nearest2x(block_out_[0], block_up_[0]);
  blk2_.forward(block_up_[0], code_, block_out_[1]);
  nn::upsample_nearest2x(block_out_[1], block_up_[1]);
}

void Generator::forward_mesh_head() {
  blk3_mesh_.forward(block_up_[1], code_, mesh_trunk_);
  nn::leaky_relu(mesh_trunk_, nn::kLeakyReluSlope, mesh_trunk_);
  conv_mesh_.forward(mesh_trunk_, mesh_half_);
  symmetrize(mesh_half_, true, output_.mesh_map);
}

const GeneratorOutput& Generator::forward(const nn::Tensor& z,
                                          const std::vector<int64_t>& classes) {
  forward_trunk(z, classes);
  const std::vector<ResBlockUp*> blocks = texture_blocks();
  const nn::Tensor* input = &block_up_[1];
  for (size_t i = 0; i < blocks.size(); ++i) {
    blocks[i]->forward(*input, code_, block_out_[i + 2]);
    if (int(i) < config_.texture_upsamplings()) {
      nn::upsample_nearest2x(block_out_[i + 2], block_up_[i + 2]);
      input = &block_up_[i + 2];
    } else {
      input = &block_out_[i + 2];
    }
  }
  blk6_.forward(*input, code_, blk6_out_);
  nn::leaky_relu(blk6_out_, nn::kLeakyReluSlope, blk6_out_);
  conv_final_.forward(blk6_out_, texture_half_);
  nn::tanh(texture_half_, texture_half_);
  symmetrize(texture_half_, false, output_.texture);
  forward_mesh_head();
  texture_current_ = true;
  return output_;
}

const nn::Tensor& Generator::forward_mesh(const nn::Tensor& z,
                                          const std::vector<int64_t>& classes) {
  forward_trunk(z, classes);
  forward_mesh_head();
  texture_current_ = false;
  return output_.mesh_map;
}

void Generator::backward(const nn::Tensor& texture_gradient, const nn::Tensor& mesh_gradient,
                         nn::Tensor* z_gradient, bool weight_gradients) {
  if (!texture_current_) {
    throw Error("generator: backward needs a full forward (the last one was forward_mesh)");
  }
  const int n = code_.n();
  code_gradient_.resize(code_.shape());
  code_gradient_.set_zero();
  trunk_gradient_.resize(block_up_[1].shape());
  trunk_gradient_.set_zero();
  const bool w = weight_gradients;
  if (texture_gradient.size() > 0) {
    nn::check_shape(texture_gradient, output_.texture.shape(), "generator texture gradient");
    symmetrize_adjoint(texture_gradient, false, gradient_a_);
    nn::tanh_backward(texture_half_, gradient_a_, gradient_a_);
    conv_final_.backward(gradient_a_, &gradient_b_, w);
    nn::leaky_relu_backward(blk6_out_, gradient_b_, nn::kLeakyReluSlope, gradient_b_);
    blk6_.backward(gradient_b_, gradient_a_, code_gradient_, w);
    const std::vector<ResBlockUp*> blocks = texture_blocks();
    for (size_t i = blocks.size(); i-- > 0;) {
      if (int(i) < config_.texture_upsamplings()) {
        nn::upsample_nearest2x_backward(gradient_a_, gradient_b_);
      } else {
        std::swap(gradient_a_, gradient_b_);
      }
      blocks[i]->backward(gradient_b_, gradient_a_, code_gradient_, w);
    }
    trunk_gradient_.flat() += gradient_a_.flat();
  }
  if (mesh_gradient.size() > 0) {
    nn::check_shape(mesh_gradient, output_.mesh_map.shape(), "generator mesh-map gradient");
    symmetrize_adjoint(mesh_gradient, true, gradient_a_);
    conv_mesh_.backward(gradient_a_, &gradient_b_, w);
    nn::leaky_relu_backward(mesh_trunk_, gradient_b_, nn::kLeakyReluSlope, gradient_b_);
    blk3_mesh_.backward(gradient_b_, gradient_a_, code_gradient_, w);
    trunk_gradient_.flat() += gradient_a_.flat();
  }
  nn::upsample_nearest2x_backward(trunk_gradient_, gradient_b_);
  blk2_.backward(gradient_b_, gradient_a_, code_gradient_, w);
  nn::upsample_nearest2x_backward(gradient_a_, gradient_b_);
  blk1_.backward(gradient_b_, gradient_a_, code_gradient_, w);
  gradient_a_.resize(n, fc_.out_features());
  fc_.backward(gradient_a_, &gradient_b_, w);
  code_gradient_.flat() += gradient_b_.flat();
  if (z_gradient) {
    z_gradient->resize(n, config_.latent_dim);
    z_gradient->rows() = code_gradient_.rows().leftCols(config_.latent_dim);
  }
  if (emb_class_ && w) {
    gradient_a_.resize(n, config_.latent_dim);
    gradient_a_.rows() = code_gradient_.rows().rightCols(config_.latent_dim);
    emb_class_->backward(gradient_a_);
  }
}

void Generator::set_training(bool training) {
  for (ResBlockUp* block :
       {&blk1_, &blk2_, &blk3a_, &blk3b_, &blk4_, &blk5_, &blk6_, &blk3_mesh_}) {
    block->set_training(training);
  }
}

void Generator::set_precision(nn::Precision precision) {
  precision_ = precision;
  for (nn::Conv2d* conv : spectral_normalized_convolutions()) conv->set_precision(precision);
}

std::vector<nn::BatchNorm*> Generator::batch_norms() {
  std::vector<nn::BatchNorm*> result;
  for (ResBlockUp* block :
       {&blk1_, &blk2_, &blk3a_, &blk3b_, &blk4_, &blk5_, &blk6_, &blk3_mesh_}) {
    result.push_back(&block->norm1.norm);
    result.push_back(&block->norm2.norm);
  }
  return result;
}

std::vector<nn::Parameter*> Generator::parameters() {
  std::vector<nn::Parameter*> result;
  if (emb_class_) result.push_back(&emb_class_->weight);
  for (nn::Parameter* p : fc_.parameters()) result.push_back(p);
  for (ResBlockUp* block :
       {&blk1_, &blk2_, &blk3a_, &blk3b_, &blk4_, &blk5_, &blk6_, &blk3_mesh_}) {
    for (nn::Parameter* p : block->parameters()) result.push_back(p);
  }
  for (nn::Conv2d* conv : {&conv_final_, &conv_mesh_}) {
    for (nn::Parameter* p : conv->parameters()) result.push_back(p);
  }
  return result;
}

std::vector<nn::StateEntry> Generator::state() {
  std::vector<nn::StateEntry> entries;
  if (emb_class_) {
    entries.push_back({emb_class_->weight.name,
                       &emb_class_->weight.value,
                       {emb_class_->count(), emb_class_->dim()}});
  }
  entries.push_back({fc_.weight.name, &fc_.weight.value, {fc_.out_features(), fc_.in_features()}});
  entries.push_back({fc_.bias.name, &fc_.bias.value, {fc_.out_features()}});
  const auto head = [&](nn::Conv2d& conv) {
    const nn::Shape s = conv.weight.value.shape();
    entries.push_back({conv.weight.name, &conv.weight.value, {s.n, s.c, s.h, s.w}});
    entries.push_back({conv.bias.name, &conv.bias.value, {s.n}});
  };
  // The reference's module order (method-reference Appendix A).
  for (ResBlockUp* block : {&blk1_, &blk2_, &blk3a_, &blk3b_, &blk4_, &blk5_, &blk6_}) {
    block->append_state(entries);
  }
  head(conv_final_);
  blk3_mesh_.append_state(entries);
  head(conv_mesh_);
  return entries;
}

int64_t Generator::parameter_count() {
  int64_t count = 0;
  for (const nn::Parameter* p : parameters()) count += p->value.size();
  return count;
}

double Generator::forward_flops_per_sample() {
  double flops = 2.0 * double(fc_.in_features()) * fc_.out_features();
  nn::Shape shape{1, config_.widths[0], config_.base_height(), config_.base_width()};
  const auto block_flops = [&](ResBlockUp& block, nn::Shape input) {
    double total = 0.0;
    for (nn::Conv2d* conv : block.convolutions()) {
      nn::Shape in = input;
      in.c = conv->in_channels();
      total += conv->forward_flops(in);
    }
    return total;
  };
  for (ResBlockUp* block : {&blk1_, &blk2_}) {
    flops += block_flops(*block, shape);
    shape = {1, block->out_channels(), 2 * shape.h, 2 * shape.w};
  }
  flops += block_flops(blk3_mesh_, shape);
  flops += conv_mesh_.forward_flops({1, config_.widths[8], shape.h, shape.w});
  const std::vector<ResBlockUp*> blocks = texture_blocks();
  for (size_t i = 0; i < blocks.size(); ++i) {
    flops += block_flops(*blocks[i], shape);
    const int scale = int(i) < config_.texture_upsamplings() ? 2 : 1;
    shape = {1, blocks[i]->out_channels(), scale * shape.h, scale * shape.w};
  }
  flops += block_flops(blk6_, shape);
  flops += conv_final_.forward_flops({1, config_.widths[7], shape.h, shape.w});
  return flops;
}

void Generator::initialize_weights(uint32_t seed) {
  std::mt19937 rng(seed);
  int fan_in = 1;
  for (nn::Parameter* p : parameters()) {
    if (emb_class_ && p == &emb_class_->weight) {
      std::normal_distribution<float> normal;
      for (Eigen::Index i = 0; i < p->value.size(); ++i) p->value.data()[i] = normal(rng);
      continue;
    }
    // A bias follows its layer's weight in parameters() and takes the same fan-in.
    if (p->name.size() > 7 && p->name.compare(p->name.size() - 7, 7, ".weight") == 0) {
      fan_in = int(p->value.sample_size());
    }
    fill_uniform(p->value, 1.0f / std::sqrt(float(fan_in)), rng);
  }
  conv_mesh_.weight.value.set_zero();
  conv_mesh_.bias.value.set_zero();
}

}  // namespace meshinv::prior
