#include "core/prior/generator.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "core/nn/state_dict.h"
#include "core/prior/generator_file.h"
#include "geometry/error.h"
#include "tests/core/nn/gradient_check.h"
#include "tests/core/prior/small_generator_config.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::prior;

namespace {

GeneratorConfig small_config() { return test::small_generator_config(4); }

// Random weights everywhere, the mesh head included (it is zero after initialisation), and
// running statistics away from (0, 1).
void randomize(Generator& generator, uint32_t seed) {
  generator.initialize_weights(seed);
  std::mt19937 rng(seed);
  for (const nn::StateEntry& entry : generator.state()) {
    if (entry.name.find("conv_mesh") != std::string::npos)
      test::fill_normal(*entry.tensor, rng, 0.1f);
    if (entry.name.find("running_mean") != std::string::npos)
      test::fill_normal(*entry.tensor, rng, 0.1f);
    if (entry.name.find("running_var") != std::string::npos) entry.tensor->flat().setConstant(0.8f);
  }
}

nn::Tensor latent(int n, int dim, std::mt19937& rng) {
  return test::random_tensor({n, dim, 1, 1}, rng);
}

}  // namespace

TEST_CASE(
    "generator maps are symmetric in u with constant poles and the official size has 13.06M "
    "parameters") {
  Generator official{GeneratorConfig()};
  CHECK(official.parameter_count() == 13062534);
  CHECK(official.state().size() == 123);  // 179 official entries − 20·2 u/v − 16 counters

  Generator generator(small_config());
  randomize(generator, 1);
  std::mt19937 rng(2);
  const GeneratorOutput& out = generator.forward(latent(2, 6, rng), {0, 3});
  REQUIRE(out.texture.shape() == nn::Shape{2, 3, 128, 128});
  REQUIRE(out.mesh_map.shape() == nn::Shape{2, 3, 8, 8});
  CHECK(out.texture.flat().cwiseAbs().maxCoeff() < 1.0f);
  for (int b = 0; b < 2; ++b) {
    for (int c = 0; c < 3; ++c) {
      for (int y = 0; y < 128; ++y) {
        for (int x = 0; x < 128; ++x) {
          REQUIRE(out.texture.at(b, c, y, x) ==
                  out.texture.at(b, c, y, ((64 - 1 - x) % 128 + 128) % 128));
        }
      }
      for (int x = 0; x < 8; ++x) {
        CHECK(out.mesh_map.at(b, c, 0, x) == out.mesh_map.at(b, c, 0, 0));
        CHECK(out.mesh_map.at(b, c, 7, x) == out.mesh_map.at(b, c, 7, 0));
        CHECK(out.mesh_map.at(b, c, 3, x) == out.mesh_map.at(b, c, 3, ((4 - 1 - x) % 8 + 8) % 8));
      }
    }
  }
  // A freshly initialised generator has the reference's zero mesh head: a zero mesh map.
  generator.initialize_weights(3);
  CHECK(generator.forward(latent(1, 6, rng), {1}).mesh_map.flat().isZero());
}

// The network has ~10⁵ LeakyReLU kinks; even a 1e-4 step crosses a few, which moves a central
// difference by a few percent (it converges linearly in the step). The exact checks are the
// PyTorch VJP parity (tests/parity/generator_parity.py, ~1e-6 relative) and the ResBlockUp test;
// this one catches a missing or doubled path through the whole network.
TEST_CASE("generator_backward matches central differences for z and weights") {
  for (const bool training : {false, true}) {
    INFO("training " << training);
    Generator generator(small_config());
    randomize(generator, 4);
    generator.set_training(training);
    std::mt19937 rng(5);
    nn::Tensor z = latent(3, 6, rng);
    const std::vector<int64_t> classes = {2, 0, 2};
    const GeneratorOutput& out = generator.forward(z, classes);
    const nn::Tensor texture_upstream = test::random_tensor(out.texture.shape(), rng, 0.1f);
    const nn::Tensor mesh_upstream = test::random_tensor(out.mesh_map.shape(), rng);
    nn::Tensor z_gradient;
    for (nn::Parameter* p : generator.parameters()) p->gradient.set_zero();
    generator.backward(texture_upstream, mesh_upstream, &z_gradient, true);
    const auto loss = [&] {
      const GeneratorOutput& o = generator.forward(z, classes);
      return test::dot(o.texture, texture_upstream) + test::dot(o.mesh_map, mesh_upstream);
    };
    test::check_directional_derivatives("z", z, z_gradient, loss, rng, 1e-4f, 5e-2);
    for (nn::Parameter* p : generator.parameters()) {
      const std::string& name = p->name;
      if (name != "emb_class.weight" && name != "fc.weight" && name != "blk1.conv1.weight" &&
          name != "blk2.shortcut.weight" && name != "blk3b.norm2.fc_gamma.weight" &&
          name != "blk6.conv2.weight" && name != "conv_final.bias" &&
          name != "blk3_mesh.norm1.fc_beta.bias" && name != "conv_mesh.weight") {
        continue;
      }
      const nn::Tensor gradient = p->gradient;
      test::check_directional_derivatives(name, p->value, gradient, loss, rng, 1e-4f, 5e-2, 2);
    }
    // Only the texture: the mesh branch adds nothing.
    nn::Tensor texture_only;
    generator.forward(z, classes);
    generator.backward(texture_upstream, nn::Tensor(), &texture_only, false);
    CHECK((texture_only.flat() - z_gradient.flat()).norm() > 0);
  }
}

TEST_CASE("generator forward_mesh gives forward's mesh map without the texture branch") {
  Generator generator(small_config());
  randomize(generator, 7);
  std::mt19937 rng(8);
  const nn::Tensor z = latent(2, 6, rng);
  const nn::Tensor mesh_map = generator.forward(z, {1, 3}).mesh_map;
  const nn::Tensor& mesh_only = generator.forward_mesh(z, {1, 3});
  REQUIRE(mesh_only.shape() == mesh_map.shape());
  CHECK(mesh_only.flat() == mesh_map.flat());
  CHECK_THROWS_WITH_AS(generator.backward(nn::Tensor(), mesh_map, nullptr, false),
                       doctest::Contains("needs a full forward"), Error);
  generator.forward(z, {1, 3});
  generator.backward(nn::Tensor(), mesh_map, nullptr, false);
}

TEST_CASE("generator files round-trip and bad ones are rejected by file and tensor") {
  const test::ScratchFolder folder;
  Generator generator(small_config());
  randomize(generator, 6);
  const std::string path = folder.file("g.safetensors");
  save_generator(path, generator);
  std::mt19937 rng(7);
  const nn::Tensor z = latent(2, 6, rng);
  const nn::Tensor texture = generator.forward(z, {1, 2}).texture;
  auto loaded = load_generator(path);
  CHECK(loaded->config().widths == small_config().widths);
  CHECK(loaded->forward(z, {1, 2}).texture.flat() == texture.flat());
  CHECK_THROWS_WITH_AS(loaded->forward(z, {1, 4}), doctest::Contains("emb_class.weight: index 4"),
                       Error);
  CHECK_THROWS_WITH_AS(loaded->forward(latent(2, 5, rng), {1, 2}),
                       doctest::Contains("z must be N × 6"), Error);

  const auto expect_error = [&](const std::string& file, const std::string& expected) {
    INFO("expected: " << expected);
    try {
      load_generator(file);
      FAIL("accepted");
    } catch (const Error& e) {
      INFO("message: " << std::string(e.what()));
      CHECK(std::string(e.what()).find(file) != std::string::npos);
      CHECK(std::string(e.what()).find(expected) != std::string::npos);
    }
  };
  // Truncated: a copy cut in the middle of the data.
  const std::string truncated = folder.file("truncated.safetensors");
  std::filesystem::copy_file(path, truncated);
  std::filesystem::resize_file(truncated, std::filesystem::file_size(path) / 2);
  expect_error(truncated, "outside the");
  // Wrong magic: a PyTorch zip checkpoint where a model belongs.
  const std::string zip = folder.file("checkpoint.pth");
  std::ofstream(zip, std::ios::binary) << "PK\x03\x04" << std::string(200, '\x01');
  expect_error(zip, "not a safetensors file");

  std::vector<nn::StateEntry> entries = generator.state();
  const auto write = [&](const std::string& name,
                         const std::map<std::string, std::string>& metadata,
                         const std::vector<nn::StateEntry>& list) {
    nn::write_state(folder.file(name), metadata, list);
    return folder.file(name);
  };
  // A configuration that does not match the tensors.
  GeneratorConfig wider = small_config();
  wider.widths[3] = 7;
  expect_error(write("wider.safetensors", wider.to_metadata(), entries),
               "tensor \"blk3a.conv2.weight\": shape (6, 6, 3, 3), expected (7, 6, 3, 3)");
  GeneratorConfig unconditional = small_config();
  unconditional.class_count = 0;
  expect_error(write("unconditional.safetensors", unconditional.to_metadata(), entries),
               "tensor \"fc.weight\": shape (16, 12), expected (16, 6)");
  // Bad metadata.
  std::map<std::string, std::string> metadata = small_config().to_metadata();
  metadata["texture_resolution"] = "256";
  expect_error(write("sizes.safetensors", metadata, entries), "must be 2, 4, 8 or 16 × mesh_resolution (8)");
  metadata = small_config().to_metadata();
  metadata["template_rings"] = "20";
  expect_error(write("rings.safetensors", metadata, entries), "template_rings must be 16 or 31, got 20");
  // The template a model's mesh maps deform travels with the file; files without it (the
  // official checkpoints, converted) are CUB's 16-ring template.
  GeneratorConfig cars = small_config();
  cars.template_rings = 31;
  CHECK(load_generator(write("cars.safetensors", cars.to_metadata(), entries))->config().template_rings == 31);
  metadata = small_config().to_metadata();
  metadata.erase("template_rings");
  CHECK(load_generator(write("cub.safetensors", metadata, entries))->config().template_rings == 16);
  metadata["widths"] = "8,8,6";
  expect_error(write("widths.safetensors", metadata, entries), "must list 9 integers");
  metadata["architecture"] = "vgg19";
  expect_error(write("vgg.safetensors", metadata, entries), "not a generator model");
  metadata.erase("architecture");
  expect_error(write("none.safetensors", metadata, entries), "not a generator model");
  // A missing and an unexpected tensor.
  std::vector<nn::StateEntry> fewer(entries.begin(), entries.end() - 1);
  expect_error(write("missing.safetensors", small_config().to_metadata(), fewer),
               "tensor \"conv_mesh.bias\" is missing");
  nn::Tensor extra(3, 1);
  std::vector<nn::StateEntry> more = entries;
  more.push_back({"blk1.conv1.weight_u", &extra, {3}});
  expect_error(write("more.safetensors", small_config().to_metadata(), more),
               "unexpected tensor \"blk1.conv1.weight_u\"");
  // A NaN weight.
  generator.state()[5].tensor->data()[2] = std::nanf("");
  expect_error(write("nan.safetensors", small_config().to_metadata(), generator.state()),
               "tensor \"" + generator.state()[5].name + "\": holds a non-finite value");
  expect_error(folder.file("absent.safetensors"), "no such model file");
}
