// GAN training throughput by component (docs/performance.md, docs/training.md): a few iterations
// of `meshinv train`'s trainer for the small or the official configuration on a tiny pseudo-GT
// set made like the tests' (tests/support/tiny_pseudogt.h), then seconds per generated image for
// each component and images per second. A whole G + 2 D cycle is 3 iterations; the count is
// rounded up to whole cycles. With `layers`, then the UV discriminators' convolutions one by one
// at a discriminator step's input (real and fake: 2 × batch samples): forward, weight gradient
// and input gradient, min of 5 runs, wall-clock and process CPU milliseconds.
// Usage: train_timing (small|official) [iterations=6] [batch=the configuration's] [layers]
#include <malloc.h>
#include <time.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>

#include "core/train/gan_trainer.h"
#include "core/train/uv_discriminators.h"
#include "geometry/template_sphere.h"
#include "tests/support/tiny_pseudogt.h"

using namespace meshinv;

namespace {

struct Cost {
  double wall = 1e30, cpu = 1e30;  // milliseconds, min over runs
};

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

template <typename Work>
Cost measure(Work&& work) {
  constexpr int kRuns = 5;
  Cost cost;
  for (int run = 0; run < kRuns; ++run) {
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = cpu_seconds();
    work();
    cost.cpu = std::min(cost.cpu, 1e3 * (cpu_seconds() - cpu_start));
    cost.wall = std::min(
        cost.wall,
        1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return cost;
}

nn::Tensor random_tensor(const nn::Shape& shape, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
  nn::Tensor t(shape);
  for (float& x : t.flat()) x = uniform(rng);
  return t;
}

// The discriminator's convolutions as uv_discriminator.cpp builds them (method-reference §2.2).
void time_layers(const std::string& label, const std::vector<train::UvLayer>& layers,
                 nn::Shape input) {
  std::vector<train::UvLayer> all = layers;
  all.push_back({train::kOutputKernel, 1, 1});
  for (size_t i = 0; i < all.size(); ++i) {
    nn::Conv2dOptions options;
    options.kernel_h = options.kernel_w = all[i].kernel;
    options.stride_h = options.stride_w = all[i].stride;
    options.pad_h = options.pad_w = all[i].kernel == 4 ? 1 : all[i].kernel / 2;
    options.mode_w = nn::PaddingMode::circular;
    nn::Conv2d conv("conv", input.c, all[i].out_channels, options);
    conv.weight.value = random_tensor(conv.weight.value.shape(), 7);
    const nn::Tensor x = random_tensor(input, 8);
    nn::Tensor y, dx;
    conv.forward(x, y);
    const nn::Tensor dy = random_tensor(y.shape(), 9);
    const Cost forward = measure([&] { conv.forward(x, y); });
    const Cost weights = measure([&] { conv.backward(dy, nullptr, true); });
    const Cost inputs = measure([&] { conv.backward(dy, &dx, false); });
    std::printf("  %s %zu %-18s -> %-18s %9.2f %9.2f %9.2f   (cpu %8.2f %8.2f %8.2f)\n",
                label.c_str(), i, input.to_string().c_str(), y.shape().to_string().c_str(),
                forward.wall, weights.wall, inputs.wall, forward.cpu, weights.cpu, inputs.cpu);
    input = y.shape();
  }
}

}  // namespace

int main(int argc, char** argv) {
  // As `meshinv` does (tools/meshinv.cpp): fresh pages are expensive here (build-notes).
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  const std::string name = argc > 1 ? argv[1] : "small";
  int iterations = argc > 2 ? std::atoi(argv[2]) : 6;
  iterations = std::max(3, (iterations + 2) / 3 * 3);
  train::TrainingConfig config = train::training_config(name, 0);
  if (argc > 3) config.batch_size = std::atoi(argv[3]);
  const bool layers = argc > 4 && std::strcmp(argv[4], "layers") == 0;
  const std::string folder =
      (std::filesystem::temp_directory_path() / ("train_timing_" + std::to_string(::getpid())))
          .string();
  test::TinyPseudoGtOptions options;
  options.items = 2 * config.batch_size;
  options.texture_resolution = config.generator.texture_resolution;
  options.photo_size = config.image_size;
  options.rings = config.generator.template_rings;
  test::write_tiny_pseudogt(folder, options);
  const train::PseudoGtDataset set(folder);
  train::GanTrainer trainer(config, set, make_template_sphere(config.generator.template_rings), 1);
  trainer.step();  // warm-up: first-touch allocations
  trainer.step();
  trainer.step();
  const train::TrainingTimings warm = trainer.timings();
  for (int i = 0; i < iterations; ++i) trainer.step();
  const train::TrainingTimings& t = trainer.timings();
  const double images = double(t.generated_images - warm.generated_images);
  std::printf(
      "%s configuration: batch %d, %d iterations (%d G steps), generator %lld "
      "parameters, UV discriminators %lld, PatchGAN %lld\n",
      name.c_str(), config.batch_size, iterations, iterations / 3,
      (long long)trainer.generator().generator().parameter_count(),
      (long long)trainer.uv_discriminators().parameter_count(),
      (long long)trainer.patch_discriminator().parameter_count());
  const struct {
    const char* label;
    double train::TrainingTimings::*field;
  } rows[] = {{"data loading", &train::TrainingTimings::data},
              {"G forward", &train::TrainingTimings::generator_forward},
              {"G backward", &train::TrainingTimings::generator_backward},
              {"UV Ds forward", &train::TrainingTimings::uv_forward},
              {"UV Ds backward", &train::TrainingTimings::uv_backward},
              {"render", &train::TrainingTimings::render},
              {"render backward + flatness", &train::TrainingTimings::render_backward},
              {"PatchGAN forward", &train::TrainingTimings::patch_forward},
              {"PatchGAN backward", &train::TrainingTimings::patch_backward},
              {"Adam + EMA", &train::TrainingTimings::optimiser}};
  double total = 0;
  for (const auto& row : rows) {
    const double seconds = t.*row.field - warm.*row.field;
    total += seconds;
    std::printf("  %-28s %8.2f ms/image\n", row.label, 1e3 * seconds / images);
  }
  std::printf("  %-28s %8.2f ms/image  ->  %.2f images/s\n", "total", 1e3 * total / images,
              images / total);
  std::filesystem::remove_all(folder);
  if (layers) {
    const int n = 2 * config.batch_size, texture = config.generator.texture_resolution,
              mesh = config.generator.mesh_resolution;
    std::printf(
        "UV discriminator layers (ms, min of 5): forward, weight gradient, input gradient\n");
    time_layers("texture", config.texture_layers,
                {n, train::kTextureAlphaChannels + train::kPositionalChannels, texture, texture});
    time_layers("mesh   ", config.mesh_layers,
                {n, train::kTextureAlphaChannels + 3 + train::kPositionalChannels, mesh, mesh});
  }
  return 0;
}
