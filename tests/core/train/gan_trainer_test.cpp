#include "core/train/gan_trainer.h"

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>

#include "core/prior/generator_file.h"
#include "core/train/generator_average.h"
#include "geometry/error.h"
#include "geometry/template_sphere.h"
#include "tests/core/nn/gradient_check.h"
#include "tests/core/train/tiny_training.h"
#include "tests/support/tiny_pseudogt.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::train;

namespace {

std::vector<float> flat_state(const std::vector<nn::StateEntry>& state) {
  std::vector<float> all;
  for (const nn::StateEntry& e : state) {
    all.insert(all.end(), e.tensor->data(), e.tensor->data() + e.tensor->size());
  }
  return all;
}

bool finite(const IterationLog& l) {
  for (double v : {l.uv_real, l.uv_fake, l.patch_real, l.patch_fake, l.generator_uv,
                   l.generator_patch, l.flatness}) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("EMA decay follows the warm-up schedule") {
  CHECK(average_decay(0) == doctest::Approx(std::pow(0.999, 100)));
  CHECK(average_decay(9) == doctest::Approx(std::pow(0.999, 100)));
  CHECK(average_decay(10) == doctest::Approx(std::pow(0.999, 10)));
  CHECK(average_decay(100) == doctest::Approx(0.999));
}

TEST_CASE("batch_renderer backward and flatness match central differences") {
  const Mesh sphere = make_template_sphere(16);
  BatchRenderer renderer(sphere, 32, 24);
  std::mt19937 rng(9);
  nn::Tensor textures = meshinv::test::random_tensor({1, 3, 16, 16}, rng, 0.5f);
  nn::Tensor maps = meshinv::test::random_tensor({1, 3, 32, 32}, rng, 0.02f);
  WeakPerspectiveCamera<float> camera;
  camera.scale = 0.8f;
  camera.quaternion = Eigen::Vector4f(0.95f, 0.1f, 0.3f, 0.0f).normalized();
  const std::vector<WeakPerspectiveCamera<float>> cameras = {camera};
  const nn::Tensor upstream =
      meshinv::test::random_tensor(renderer.render(textures, maps, cameras).shape(), rng);
  nn::Tensor texture_gradient, mesh_gradient;
  renderer.backward(upstream, texture_gradient, mesh_gradient);
  const auto image_loss = [&] {
    return meshinv::test::dot(renderer.render(textures, maps, cameras), upstream);
  };
  // The image is linear in the texture: exact.
  meshinv::test::check_directional_derivatives("texture", textures, texture_gradient, image_loss,
                                               rng, 1e-2f, 1e-3);
  nn::Tensor flat_gradient(maps.shape());
  flat_gradient.set_zero();
  renderer.flatness(maps, 1.0f, 1, &flat_gradient);
  meshinv::test::check_directional_derivatives(
      "flatness", maps, flat_gradient, [&] { return renderer.flatness(maps, 1.0f, 1, nullptr); },
      rng, 1e-4f, 1e-2);
  CHECK(mesh_gradient.flat().cwiseAbs().maxCoeff() > 0);  // edges move with the mesh map
}

TEST_CASE("a few training iterations: finite losses, every network changes, the model loads") {
  test::ScratchFolder folder;
  test::write_tiny_pseudogt(folder.file("pgt"), {});
  const PseudoGtDataset set(folder.file("pgt"));
  const TrainingConfig config = test::tiny_training_config();
  const Mesh sphere = make_template_sphere(16);
  GanTrainer trainer(config, set, sphere, 5);
  const std::vector<float> g0 = flat_state(trainer.generator().state());
  const std::vector<float> uv0 = flat_state(trainer.uv_discriminators().state());
  const std::vector<float> p0 = flat_state(trainer.patch_discriminator().state());
  const std::vector<float> a0 = flat_state(trainer.average().state());
  CHECK(a0 == g0);
  for (int i = 0; i < 6; ++i) {
    const IterationLog l = trainer.step();
    CHECK(finite(l));
    CHECK(l.generator_step == (i % 3 == 0));
    if (l.generator_step) {
      CHECK(l.generator_patch > 0);
      CHECK(l.flatness >= 0);
    } else {
      CHECK(l.uv_real + l.uv_fake > 0);
      CHECK(l.patch_real + l.patch_fake > 0);
    }
  }
  CHECK(flat_state(trainer.generator().state()) != g0);
  CHECK(flat_state(trainer.uv_discriminators().state()) != uv0);
  CHECK(flat_state(trainer.patch_discriminator().state()) != p0);
  const std::vector<float> average = flat_state(trainer.average().state());
  CHECK(average != a0);
  CHECK(average != flat_state(trainer.generator().state()));
  trainer.save_model(folder.file("model.safetensors"));
  auto loaded = prior::load_generator(folder.file("model.safetensors"));
  CHECK(loaded->config().texture_resolution == 64);
  nn::Tensor z(1, 4);
  z.set_zero();
  CHECK(loaded->forward(z, {}).texture.flat().allFinite());
}

TEST_CASE("resume is exact: 2k iterations equal k, checkpoint, reload in a new trainer, k") {
  test::ScratchFolder folder;
  test::write_tiny_pseudogt(folder.file("pgt"), {});
  const PseudoGtDataset set(folder.file("pgt"));
  const TrainingConfig config = test::tiny_training_config();
  const Mesh sphere = make_template_sphere(16);
  const int k = 4;
  GanTrainer straight(config, set, sphere, 8);
  for (int i = 0; i < 2 * k; ++i) straight.step();

  {
    GanTrainer first(config, set, sphere, 8);
    for (int i = 0; i < k; ++i) first.step();
    first.save_checkpoint(folder.file("checkpoint.safetensors"));
  }
  GanTrainer resumed(config, set, sphere, 8);
  resumed.load_checkpoint(folder.file("checkpoint.safetensors"));
  CHECK(resumed.iteration() == k);
  for (int i = 0; i < k; ++i) resumed.step();

  CHECK(training_log_csv(resumed.log()) == training_log_csv(straight.log()));
  CHECK(flat_state(resumed.generator().state()) == flat_state(straight.generator().state()));
  CHECK(flat_state(resumed.average().state()) == flat_state(straight.average().state()));
  CHECK(flat_state(resumed.uv_discriminators().state()) ==
        flat_state(straight.uv_discriminators().state()));
  CHECK(flat_state(resumed.patch_discriminator().state()) ==
        flat_state(straight.patch_discriminator().state()));

  // Another seed's checkpoint is refused, naming the file.
  GanTrainer other(config, set, sphere, 9);
  try {
    other.load_checkpoint(folder.file("checkpoint.safetensors"));
    FAIL("loaded another seed's checkpoint");
  } catch (const Error& error) {
    CHECK(std::string(error.what()).find("checkpoint has seed = 8, this training has 9") !=
          std::string::npos);
  }
}
