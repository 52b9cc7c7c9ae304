// meshinv train: GAN pre-training of the generator on a pseudo-GT set, run by
// core/train/training_run.h (checkpoints, exact resume, curves, samples, report); under
// `mpirun -np R` data-parallel over R ranks (core/train/gan_trainer.h), rank 0 printing.
#include <cstdio>
#include <exception>
#include <iostream>
#include <memory>
#include <optional>

#include "core/scaleout/launched_communicator.h"
#include "core/scaleout/rank_agreement.h"
#include "core/train/fitted_template.h"
#include "core/train/training_run.h"
#include "geometry/error.h"
#include "geometry/template_sphere.h"
#include "geometry/user_paths.h"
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
    "       [--batch B] [--iterations N] [--seed S] [--resume] [--checkpoint-every K]\n"
    "under mpirun -np R: R ranks share each batch of B (docs/training.md)\n";

// What the progress bar shows after the bar: the latest UV discriminator and generator losses
// (each from the latest step of its kind) and the throughput of this run, per rank with more
// than one.
std::string progress_note(const train::IterationLog& d, const train::IterationLog& g,
                          const train::TrainingTimings& t, int ranks) {
  const double images_per_second = t.total() > 0 ? double(t.generated_images) / t.total() : 0;
  char note[128];
  if (ranks > 1) {
    std::snprintf(note, sizeof note, "D uv %.3f/%.3f  G uv %.3f  %d ranks × %.2f img/s", d.uv_real,
                  d.uv_fake, g.generator_uv, ranks, images_per_second);
  } else {
    std::snprintf(note, sizeof note, "D uv %.3f/%.3f  G uv %.3f  %.2f img/s", d.uv_real, d.uv_fake,
                  g.generator_uv, images_per_second);
  }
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

// What a run needs, made on every rank.
struct Training {
  train::TrainingRunSettings run;
  std::unique_ptr<train::PseudoGtDataset> dataset;
  train::TrainingConfig config;
  Mesh template_mesh;
  std::unique_ptr<train::GanTrainer> trainer;
};

std::unique_ptr<Training> prepare(const Arguments& args, scaleout::Communicator& communicator) {
  auto training = std::make_unique<Training>();
  training->run = training_run(args);
  training->dataset = std::make_unique<train::PseudoGtDataset>(training->run.pseudogt);
  training->config = training_config(args, *training->dataset, training->run.pseudogt);
  training->template_mesh = make_template_sphere(training->config.generator.template_rings);
  training->trainer = std::make_unique<train::GanTrainer>(
      training->config, *training->dataset, training->template_mesh, uint64_t(training->run.seed),
      communicator);
  train::start_or_resume(*training->trainer, training->run);
  return training;
}

// Steps the prepared run, with the progress on rank 0. A rank that fails here may leave the
// others waiting in a sum, so with more than one rank a failure ends the whole job.
void train_prepared(Training& training, bool quiet, scaleout::Communicator& communicator) {
  train::GanTrainer& trainer = *training.trainer;
  const int ranks = communicator.size();
  if (!quiet) {
    std::cerr << "meshinv train: "
              << train::run_description(trainer, training.config, *training.dataset) << "\n";
  }
  ProgressBar progress("train", training.run.iterations, quiet);
  train::IterationLog discriminator, generator;  // the latest step of each kind
  try {
    train::run_training(trainer, training.run, training.dataset->size(), training.template_mesh,
                        [&](const train::IterationLog& l) {
                          (l.generator_step ? generator : discriminator) = l;
                          progress.update(
                              int(trainer.iteration()),
                              progress_note(discriminator, generator, trainer.timings(), ranks));
                        });
  } catch (const Cancelled&) {
    throw;  // every rank at once (run_training), none left waiting
  } catch (const std::exception& error) {
    if (ranks == 1) throw;
    std::cerr << "meshinv train: rank " << communicator.rank() << " of " << ranks
              << ": error: " << with_user_paths(error.what()) << "; ending every rank\n";
    communicator.abort(1);
  }
}

}  // namespace

int run_train_command(int argc, char** argv) {
  const std::unique_ptr<scaleout::Communicator> communicator =
      scaleout::launched_communicator(scaleout::environment_variable);
  const bool first_rank = communicator->rank() == 0;
  if (!scaleout::same_arguments_on_every_rank(*communicator, argc, argv)) return 1;
  // Set-up problems (options, files, checkpoint) reach every rank alike: the first rank that
  // has one reports it, every rank exits non-zero.
  std::unique_ptr<Training> training;
  std::exception_ptr failure;
  bool help = false, quiet = false;
  try {
    const Arguments args(argc, argv, 2, kOptions);
    help = args.has("help");
    quiet = args.has("quiet") || !first_rank;
    if (!help) training = prepare(args, *communicator);
    if (help && first_rank) printed_help(args, kUsage, kOptions);
  } catch (...) {
    failure = std::current_exception();
  }
  const std::vector<int> failed = scaleout::ranks_where(*communicator, failure != nullptr);
  if (!failed.empty()) {
    if (communicator->rank() == failed.front()) std::rethrow_exception(failure);
    return 1;
  }
  if (help) return 0;
  try {
    train_prepared(*training, quiet, *communicator);
  } catch (const Cancelled&) {
    if (first_rank) throw;
    return 128 + cancellation_signal();  // rank 0 says it
  }
  if (!quiet) {
    std::cout << "wrote " << training->run.output << " (averaged generator after "
              << training->trainer->iteration() << " iterations); curves, samples and report in "
              << training->run.work << "\n";
  }
  return 0;
}

}  // namespace meshinv::cli
