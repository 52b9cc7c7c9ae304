// GAN training throughput by component (docs/performance.md, docs/training.md): a few iterations
// of `meshinv train`'s trainer for the small or the official configuration on a tiny pseudo-GT
// set made like the tests' (tests/support/tiny_pseudogt.h), then seconds per generated image for
// each component and images per second. A whole G + 2 D cycle is 3 iterations; the count is
// rounded up to whole cycles.
// Usage: train_timing (small|official) [iterations=6] [batch=the configuration's]
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include "core/train/gan_trainer.h"
#include "geometry/template_sphere.h"
#include "tests/support/tiny_pseudogt.h"

using namespace meshinv;

int main(int argc, char** argv) {
  const std::string name = argc > 1 ? argv[1] : "small";
  int iterations = argc > 2 ? std::atoi(argv[2]) : 6;
  iterations = std::max(3, (iterations + 2) / 3 * 3);
  train::TrainingConfig config = train::training_config(name, 0);
  if (argc > 3) config.batch_size = std::atoi(argv[3]);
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
  return 0;
}
