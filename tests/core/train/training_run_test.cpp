#include "core/train/training_run.h"

#include <doctest/doctest.h>

#include <atomic>
#include <filesystem>

#include "geometry/error.h"
#include "geometry/template_sphere.h"
#include "tests/core/train/tiny_training.h"
#include "tests/support/tiny_pseudogt.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::train;

namespace {

TrainingRunSettings tiny_run(const test::ScratchFolder& folder, int iterations) {
  TrainingRunSettings settings;
  settings.pseudogt = folder.file("pgt");
  settings.output = folder.file("model.safetensors");
  settings.work = folder.file("work");
  settings.iterations = iterations;
  settings.checkpoint_every = 2;
  return settings;
}

}  // namespace

TEST_CASE("a training run writes its products at every checkpoint and the model at the end") {
  test::ScratchFolder folder;
  test::write_tiny_pseudogt(folder.file("pgt"), {});
  const PseudoGtDataset set(folder.file("pgt"));
  const Mesh sphere = make_template_sphere(16);
  GanTrainer trainer(test::tiny_training_config(), set, sphere, 0);
  const TrainingRunSettings settings = tiny_run(folder, 3);
  start_or_resume(trainer, settings);
  std::vector<int64_t> seen;
  run_training(trainer, settings, set.size(), sphere,
               [&](const IterationLog& l) { seen.push_back(l.iteration); });
  CHECK(seen == std::vector<int64_t>{0, 1, 2});
  CHECK(trainer.iteration() == 3);
  // Iteration 2 is a checkpoint, iteration 3 the end.
  for (const char* name : {"checkpoint.safetensors", "log.csv", "loss_curves.svg", "report.json",
                           "samples_0000002.png", "samples_0000003.png"}) {
    CHECK_MESSAGE(std::filesystem::is_regular_file(folder.file("work") + "/" + name), name);
  }
  CHECK(std::filesystem::is_regular_file(settings.output));

  // The checkpoint is at the end: resuming it past the target is refused, a fresh run over it too.
  GanTrainer resumed(test::tiny_training_config(), set, sphere, 0);
  TrainingRunSettings again = tiny_run(folder, 2);
  again.resume = true;
  CHECK_THROWS_WITH_AS(start_or_resume(resumed, again),
                       doctest::Contains("the checkpoint is at iteration 3, past --iterations 2"),
                       Error);
  again.resume = false;
  CHECK_THROWS_WITH_AS(start_or_resume(resumed, again),
                       doctest::Contains("a checkpoint exists: give --resume"), Error);
}

TEST_CASE("resuming needs a checkpoint, and a cancelled run stops before its next step") {
  test::ScratchFolder folder;
  test::write_tiny_pseudogt(folder.file("pgt"), {});
  const PseudoGtDataset set(folder.file("pgt"));
  const Mesh sphere = make_template_sphere(16);
  GanTrainer trainer(test::tiny_training_config(), set, sphere, 0);
  TrainingRunSettings settings = tiny_run(folder, 2);
  settings.resume = true;
  CHECK_THROWS_WITH_AS(start_or_resume(trainer, settings),
                       doctest::Contains("work/checkpoint.safetensors: no checkpoint to resume"),
                       Error);

  const std::atomic<bool> stop{true};
  settings.resume = false;
  settings.cancellation = Cancellation(stop);
  start_or_resume(trainer, settings);
  int steps = 0;
  CHECK_THROWS_AS(
      run_training(trainer, settings, set.size(), sphere, [&](const IterationLog&) { ++steps; }),
      Cancelled);
  CHECK(steps == 0);
  CHECK(std::filesystem::is_empty(settings.work));
  CHECK_FALSE(std::filesystem::exists(settings.output));
}

TEST_CASE("the curves' series follow the log's step kinds") {
  IterationLog discriminator;
  discriminator.iteration = 1;
  discriminator.uv_real = 0.5, discriminator.uv_fake = 0.25;
  discriminator.patch_real = 0.125, discriminator.patch_fake = 2;
  IterationLog generator;
  generator.iteration = 3;
  generator.generator_step = true;
  generator.generator_uv = 4, generator.generator_patch = 8;
  const plot::TrainingLosses losses = training_losses({discriminator, generator});
  using Series = decltype(losses.uv_real);
  CHECK(losses.uv_real == Series{{1.0, 0.5}});
  CHECK(losses.uv_fake == Series{{1.0, 0.25}});
  CHECK(losses.patch_real == Series{{1.0, 0.125}});
  CHECK(losses.patch_fake == Series{{1.0, 2.0}});
  CHECK(losses.generator_uv == Series{{3.0, 4.0}});
  CHECK(losses.generator_patch == Series{{3.0, 8.0}});
}
