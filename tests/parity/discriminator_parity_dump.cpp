// Runs small UV discriminators (the texture layout with projection conditioning, the stride-first
// layout, the mesh layout) and a small PatchGAN on random inputs, and writes their state (before
// the forward), inputs, outputs and the power-iterated u, v as .npy for discriminator_parity.py,
// which rebuilds them in PyTorch from method-reference §2.2 and §2.3 and compares.
// Usage: discriminator_parity_dump OUTPUT_FOLDER
#include <filesystem>
#include <iostream>
#include <random>

#include "core/train/patch_discriminator.h"
#include "core/train/uv_discriminator.h"
#include "geometry/npy.h"

using namespace meshinv;

namespace {

void dump(const std::string& path, const nn::Tensor& t, std::vector<size_t> shape) {
  write_npy(path, {std::move(shape), std::vector<float>(t.data(), t.data() + t.size())});
}

std::vector<size_t> file_shape(const nn::StateEntry& e) {
  return std::vector<size_t>(e.file_shape.begin(), e.file_shape.end());
}

nn::Tensor random_input(nn::Shape shape, std::mt19937& rng) {
  nn::Tensor t(shape);
  std::normal_distribution<float> normal;
  for (float& v : t.flat()) v = normal(rng);
  return t;
}

void run_uv(const std::string& folder, const std::string& name, int channels, int size,
            const std::vector<train::UvLayer>& layers, int classes, std::mt19937& rng) {
  train::UvDiscriminator d(name, channels, layers, classes, rng);
  for (const nn::StateEntry& e : d.state())
    dump(folder + "/" + e.name + ".npy", *e.tensor, file_shape(e));
  const nn::Tensor x = random_input({2, channels, size, size}, rng);
  dump(folder + "/" + name + ".input.npy", x, {2, size_t(channels), size_t(size), size_t(size)});
  std::vector<int64_t> labels;
  if (classes > 0) labels = {1, int64_t(classes - 1)};
  const nn::Tensor& y = d.forward(x, labels, true);
  dump(folder + "/" + name + ".output.npy", y, {size_t(y.n()), 1, size_t(y.h()), size_t(y.w())});
  for (const nn::StateEntry& e : d.state()) {
    if (e.name.find("weight_u") != std::string::npos ||
        e.name.find("weight_v") != std::string::npos) {
      dump(folder + "/after." + e.name + ".npy", *e.tensor, file_shape(e));
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: discriminator_parity_dump OUTPUT_FOLDER\n";
    return 2;
  }
  const std::string folder = argv[1];
  std::filesystem::create_directories(folder);
  std::mt19937 rng(2022);
  run_uv(folder, "texture_d", 4, 32, {{5, 1, 8}, {4, 2, 16}, {4, 2, 16}}, 3, rng);
  run_uv(folder, "stride_d", 4, 32, {{4, 2, 8}, {4, 2, 16}}, 0, rng);
  run_uv(folder, "mesh_d", 7, 16, {{5, 1, 8}, {4, 2, 16}, {4, 2, 16}}, 0, rng);
  train::PatchDiscriminator patch("patch_d", 3, 4, rng);
  for (const nn::StateEntry& e : patch.state()) {
    dump(folder + "/" + e.name + ".npy", *e.tensor, file_shape(e));
  }
  const nn::Tensor x = random_input({2, 3, 64, 64}, rng);
  dump(folder + "/patch_d.input.npy", x, {2, 3, 64, 64});
  const nn::Tensor& y = patch.forward(x);
  dump(folder + "/patch_d.output.npy", y, {2, 1, size_t(y.h()), size_t(y.w())});
  std::cout << "wrote discriminator parity data to " << folder << "\n";
  return 0;
}
