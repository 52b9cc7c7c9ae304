#include "core/train/spectral_norm_binding.h"

#include <doctest/doctest.h>

#include <Eigen/SVD>

#include "core/train/trainable_generator.h"
#include "tests/core/nn/gradient_check.h"
#include "tests/core/train/tiny_training.h"

using namespace meshinv;
using namespace meshinv::train;

TEST_CASE("a bound spectral norm folds W_orig/σ into the conv and carries its gradient back") {
  std::mt19937 rng(1);
  nn::Conv2dOptions options;
  nn::Conv2d conv("c", 3, 4, options);
  conv.weight.value = meshinv::test::random_tensor(conv.weight.value.shape(), rng);
  conv.bias.value.set_zero();
  const nn::Tensor original = conv.weight.value;
  SpectralNormBinding binding(conv, rng);
  for (int i = 0; i < 30; ++i) binding.prepare(true);  // power iteration converges
  Eigen::Map<const nn::MatrixXfR> w(original.data(), 4, 27);
  Eigen::JacobiSVD<Eigen::MatrixXf> svd(w);
  const float sigma = svd.singularValues()[0];
  CHECK((conv.weight.value.flat() - original.flat() / sigma).cwiseAbs().maxCoeff() < 1e-5f);

  nn::Tensor x = meshinv::test::random_tensor({1, 3, 6, 6}, rng), y;
  conv.forward(x, y);
  const nn::Tensor upstream = meshinv::test::random_tensor(y.shape(), rng);
  binding.weight_orig().gradient.set_zero();
  conv.weight.gradient.set_zero();
  conv.backward(upstream, nullptr, true);
  binding.collect_gradient();
  CHECK(conv.weight.gradient.flat().cwiseAbs().maxCoeff() == 0.0f);
  const nn::Tensor analytic = binding.weight_orig().gradient;
  meshinv::test::check_directional_derivatives(
      "W_orig", binding.weight_orig().value, analytic,
      [&] {
        binding.prepare(false);
        nn::Tensor out;
        conv.forward(x, out);
        return meshinv::test::dot(out, upstream);
      },
      rng);
}

TEST_CASE("the trainable generator trains W_orig, u, v of its block convolutions") {
  // The official model spectral-normalises 20 (8 blocks × 2 + the 4 shortcuts, §9).
  CHECK(prior::Generator(prior::GeneratorConfig()).spectral_normalized_convolutions().size() == 20);
  const TrainingConfig config = test::tiny_training_config();
  auto generator = std::make_unique<prior::Generator>(config.generator);
  generator->initialize_weights(3);
  const size_t plain = generator->parameters().size();
  const size_t normalised = generator->spectral_normalized_convolutions().size();
  CHECK(normalised == 17);  // 16 block convolutions and blk3a's shortcut (8 → 4 channels)
  TrainableGenerator trainable(std::move(generator), 4);
  CHECK(trainable.parameters().size() == plain);
  size_t u_vectors = 0;
  for (const nn::StateEntry& e : trainable.state()) {
    if (e.name.find("weight_u") != std::string::npos) ++u_vectors;
    const std::string suffix = ".conv1.weight";  // replaced by weight_orig, weight_u, weight_v
    CHECK((e.name.size() < suffix.size() ||
           e.name.compare(e.name.size() - suffix.size(), suffix.size(), suffix) != 0));
  }
  CHECK(u_vectors == normalised);
  nn::Tensor z(2, config.generator.latent_dim);
  z.set_zero();
  const prior::GeneratorOutput& out = trainable.forward(z, {}, true);
  // 64² texture from the 32² mesh map: only blk3a upsamples (texture_upsamplings = 1).
  CHECK(out.texture.shape() == nn::Shape{2, 3, 64, 64});
  CHECK(out.mesh_map.shape() == nn::Shape{2, 3, 32, 32});
}
