// meshinv train: GAN pre-training of the generator on a pseudo-GT set, run by
// core/train/training_run.h (checkpoints, exact resume, curves, samples, report).
#include <cstdio>
#include <iostream>
#include <optional>

#include "core/train/fitted_template.h"
#include "core/train/training_run.h"
#include "geometry/error.h"
#include "geometry/template_sphere.h"
#include "tools/arguments.h"
#include "tools/cancellation_signals.h"
#include "tools/commands.h"
#include "tools/progress_bar.h"

namespace meshinv::cli {
namespace {

constexpr int kDefaultIterations = 30000;
constexpr int kDefaultCheckpointEvery = 500;

const std::vector<OptionSpec> kOptions = {
    {"pseudogt", true, "pseudo-GT folder (manifest.csv, from meshinv pseudogt)"},
    {"output", true, "the trained model (.safetensors, the averaged generator)"},
    {"config", true, "small (default: 128² texture, hours on 2 cores) or official (512²)"},
    {"batch", true, "batch size (default: the configuration's, small 8, official 32)"},
    {"iterations", true, "train until this many iterations in total (default 30000)"},
    {"seed", true, "seed of the weights, batches, z and mirroring (default 0)"},
    {"resume", false, "continue from the work folder's checkpoint"},
    {"checkpoint-every", true, "iterations between checkpoints, curves and samples (default 500)"},
    {"work", true, "folder for checkpoint, log, curves, samples, report (default OUTPUT.training)"},
    {"rings", true, "template rings: 31 (cars) or 16 (CUB); default: the pseudo-GT set's, else 31"},
    {"quiet", false, "no progress output"},
    {"help", false, "show this help"},
};

constexpr char kUsage[] =
    "usage: meshinv train --pseudogt PGT/ -o model.safetensors [--config small|official]\n"
    "       [--batch B] [--iterations N] [--seed S] [--resume] [--checkpoint-every K]\n";

// What the progress bar shows after the bar: the latest UV discriminator and generator losses
// (each from the latest step of its kind) and the throughput of this run.
std::string progress_note(const train::IterationLog& d, const train::IterationLog& g,
                          const train::TrainingTimings& t) {
  const double images_per_second = t.total() > 0 ? double(t.generated_images) / t.total() : 0;
  char note[96];
  std::snprintf(note, sizeof note, "D uv %.3f/%.3f  G uv %.3f  %.2f img/s", d.uv_real, d.uv_fake,
                g.generator_uv, images_per_second);
  return note;
}

// The options' run: its inputs, where it writes, and how far it trains.
train::TrainingRunSettings training_run(const Arguments& args) {
  train::TrainingRunSettings run;
  run.pseudogt = args.require("pseudogt");
  run.output = args.require("output");
  run.work = args.get("work").value_or(run.output + ".training");
  run.iterations = args.get_int("iterations", kDefaultIterations, 1);
  run.checkpoint_every = args.get_int("checkpoint-every", kDefaultCheckpointEvery, 1);
  run.seed = args.get_int("seed", 0, 0);
  run.resume = args.has("resume");
  run.cancellation = cli_cancellation();
  return run;
}

// The named configuration with the options' batch size and the template the set was fitted on.
train::TrainingConfig training_config(const Arguments& args, const train::PseudoGtDataset& dataset,
                                      const std::string& pseudogt) {
  train::TrainingConfig config =
      train::training_config(args.get("config").value_or("small"), dataset.class_count());
  config.batch_size = args.get_int("batch", config.batch_size, 1);
  const std::optional<int> fitted_rings = train::pseudogt_template_rings(pseudogt);
  config.generator.template_rings =
      args.get_int("rings", fitted_rings.value_or(config.generator.template_rings));
  train::check_template_rings(pseudogt, fitted_rings, config.generator.template_rings);
  return config;
}

}  // namespace

int run_train_command(int argc, char** argv) {
  const Arguments args(argc, argv, 2, kOptions);
  if (printed_help(args, kUsage, kOptions)) return 0;
  const train::TrainingRunSettings run = training_run(args);
  const bool quiet = args.has("quiet");
  const train::PseudoGtDataset dataset(run.pseudogt);
  const train::TrainingConfig config = training_config(args, dataset, run.pseudogt);
  const Mesh template_mesh = make_template_sphere(config.generator.template_rings);
  train::GanTrainer trainer(config, dataset, template_mesh, uint64_t(run.seed));
  train::start_or_resume(trainer, run);
  if (!quiet)
    std::cerr << "meshinv train: " << train::run_description(trainer, config, dataset) << "\n";

  ProgressBar progress("train", run.iterations, quiet);
  train::IterationLog discriminator, generator;  // the latest step of each kind
  train::run_training(trainer, run, dataset.size(), template_mesh,
                      [&](const train::IterationLog& l) {
                        (l.generator_step ? generator : discriminator) = l;
                        progress.update(int(trainer.iteration()),
                                        progress_note(discriminator, generator, trainer.timings()));
                      });
  if (!quiet) {
    std::cout << "wrote " << run.output << " (averaged generator after " << trainer.iteration()
              << " iterations); curves, samples and report in " << run.work << "\n";
  }
  return 0;
}

}  // namespace meshinv::cli
