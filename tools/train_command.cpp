// meshinv train: GAN pre-training of the generator on a pseudo-GT set (core/train), with
// checkpoints and exact resume, a progress bar, loss curves, sample grids and a JSON report; the
// final model is the averaged generator in the format `generate` and `reconstruct` load.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "core/plot/training_curves_svg.h"
#include "core/train/gan_trainer.h"
#include "core/train/sample_grid.h"
#include "core/train/training_report.h"
#include "geometry/atomic_output.h"
#include "geometry/error.h"
#include "geometry/template_sphere.h"
#include "tools/arguments.h"
#include "tools/cancellation_signals.h"
#include "tools/commands.h"
#include "tools/progress_bar.h"

namespace meshinv::cli {
namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

constexpr int kDefaultIterations = 30000;
constexpr int kDefaultCheckpointEvery = 500;
constexpr uint64_t kGridSeed = 2022;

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
    {"rings", true,
     "template rings: 31 (cars) or 16 (CUB); default: the pseudo-GT set's (its report.json), else "
     "31"},
    {"quiet", false, "no progress output"},
    {"help", false, "show this help"},
};

void write_text(const std::string& path, const std::string& text) {
  StagedOutput staged;
  const std::string temporary = staged.stage(path);
  std::ofstream out(temporary, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw file_error(path, "cannot write");
  staged.commit();
}

// The template the set's meshes were fitted on, as `meshinv pseudogt` records it in the set's
// report.json; none for a set without one. Training on another template would read every mesh map
// as a different shape.
std::optional<int> pseudogt_template_rings(const std::string& folder) {
  const std::string path = (fs::path(folder) / "report.json").string();
  if (!fs::exists(path)) return std::nullopt;
  std::ifstream in(path);
  Json report;
  try {
    in >> report;
  } catch (const Json::exception&) {
    throw file_error(path, "is not valid JSON");
  }
  if (!report.contains("template_rings")) return std::nullopt;
  if (!report["template_rings"].is_number_integer())
    throw file_error(path, "template_rings is not an integer");
  return report["template_rings"].get<int>();
}

// The log's losses as plain series per step kind, for the plot library.
plot::TrainingLosses training_losses(const std::vector<train::IterationLog>& log) {
  plot::TrainingLosses losses;
  for (const train::IterationLog& l : log) {
    const double x = double(l.iteration);
    if (l.generator_step) {
      losses.generator_uv.emplace_back(x, l.generator_uv);
      losses.generator_patch.emplace_back(x, l.generator_patch);
    } else {
      losses.uv_real.emplace_back(x, l.uv_real);
      losses.uv_fake.emplace_back(x, l.uv_fake);
      losses.patch_real.emplace_back(x, l.patch_real);
      losses.patch_fake.emplace_back(x, l.patch_fake);
    }
  }
  return losses;
}

// What the progress bar shows after the bar: the latest UV discriminator and generator losses
// (each from the latest step of its kind) and the throughput of this run.
class ProgressNote {
 public:
  void record(const train::IterationLog& l) {
    if (l.generator_step) {
      generator_ = l.generator_uv;
    } else {
      real_ = l.uv_real, fake_ = l.uv_fake;
    }
  }
  std::string text(const train::TrainingTimings& t) const {
    const double images_per_second = t.total() > 0 ? double(t.generated_images) / t.total() : 0;
    char note[96];
    std::snprintf(note, sizeof note, "D uv %.3f/%.3f  G uv %.3f  %.2f img/s", real_, fake_,
                  generator_, images_per_second);
    return note;
  }

 private:
  double real_ = 0, fake_ = 0, generator_ = 0;
};

// One training run's fixed facts: its inputs and where it writes.
struct TrainingRun {
  std::string pseudogt, output, work, checkpoint;
  int iterations = 0, every = 0, seed = 0;
  bool quiet = false;
};

TrainingRun training_run(const Arguments& args) {
  TrainingRun run;
  run.pseudogt = args.require("pseudogt");
  run.output = args.require("output");
  run.work = args.get("work").value_or(run.output + ".training");
  run.checkpoint = (fs::path(run.work) / "checkpoint.safetensors").string();
  run.iterations = args.get_int("iterations", kDefaultIterations);
  run.every = args.get_int("checkpoint-every", kDefaultCheckpointEvery);
  run.seed = args.get_int("seed", 0);
  run.quiet = args.has("quiet");
  if (run.iterations < 1) throw Error("option --iterations must be at least 1");
  if (run.every < 1) throw Error("option --checkpoint-every must be at least 1");
  if (run.seed < 0) throw Error("option --seed must be non-negative");
  return run;
}

// The named configuration with the options' batch size and the template the set was fitted on.
train::TrainingConfig training_config(const Arguments& args, const train::PseudoGtDataset& dataset,
                                      const std::string& pseudogt) {
  train::TrainingConfig config =
      train::training_config(args.get("config").value_or("small"), dataset.class_count());
  config.batch_size = args.get_int("batch", config.batch_size);
  if (config.batch_size < 1) throw Error("option --batch must be at least 1");
  const std::optional<int> fitted_rings = pseudogt_template_rings(pseudogt);
  config.generator.template_rings =
      args.get_int("rings", fitted_rings.value_or(config.generator.template_rings));
  if (fitted_rings && *fitted_rings != config.generator.template_rings) {
    throw file_error((fs::path(pseudogt) / "report.json").string(),
                     "the pseudo-GT meshes were fitted on the " + std::to_string(*fitted_rings) +
                         "-ring template; --rings " +
                         std::to_string(config.generator.template_rings) +
                         " would train on another");
  }
  return config;
}

// Resumes from the work folder's checkpoint, or makes sure a fresh run overwrites none.
void start_or_resume(train::GanTrainer& trainer, const TrainingRun& run, bool resume) {
  if (resume && !fs::exists(run.checkpoint)) {
    throw file_error(run.checkpoint, "no checkpoint to resume from (train without --resume first)");
  }
  fs::create_directories(run.work);
  if (resume) {
    trainer.load_checkpoint(run.checkpoint);
    if (trainer.iteration() > run.iterations) {
      throw file_error(run.checkpoint, "the checkpoint is at iteration " +
                                           std::to_string(trainer.iteration()) +
                                           ", past --iterations " + std::to_string(run.iterations));
    }
  } else if (fs::exists(run.checkpoint)) {
    throw file_error(run.checkpoint,
                     "a checkpoint exists: give --resume to continue it, or another "
                     "--work folder");
  }
}

// The checkpoint and, beside it, the loss log, curves, this iteration's sample grid and the report.
void write_products(train::GanTrainer& trainer, const TrainingRun& run, int items,
                    const Mesh& template_mesh) {
  trainer.save_checkpoint(run.checkpoint);
  const fs::path work(run.work);
  write_text((work / "log.csv").string(), train::training_log_csv(trainer.log()));
  write_text((work / "loss_curves.svg").string(),
             plot::training_curves_svg(training_losses(trainer.log())));
  train::SampleGridOptions grid;
  grid.seed = kGridSeed;
  grid.truncation = train::kSampleTruncation;
  char name[64];
  std::snprintf(name, sizeof name, "samples_%07lld.png", (long long)trainer.iteration());
  write_image((work / name).string(), train::sample_grid(trainer.average(), template_mesh, grid));
  write_text((work / "report.json").string(),
             train::training_report_json(trainer, {run.pseudogt, items, run.seed}));
}

void check_finite(const train::IterationLog& l, const std::string& checkpoint) {
  for (double v : {l.uv_real, l.uv_fake, l.patch_real, l.patch_fake, l.generator_uv,
                   l.generator_patch, l.flatness}) {
    if (!std::isfinite(v)) {
      throw Error("training diverged at iteration " + std::to_string(l.iteration) +
                  " (a loss is not finite); the last checkpoint is " + checkpoint);
    }
  }
}

}  // namespace

int run_train_command(int argc, char** argv) {
  const Arguments args(argc, argv, 2, kOptions);
  if (args.has("help")) {
    std::cout
        << "usage: meshinv train --pseudogt PGT/ -o model.safetensors [--config small|official]"
           "\n       [--batch B] [--iterations N] [--seed S] [--resume] [--checkpoint-every K]\n"
        << usage_lines(kOptions);
    return 0;
  }
  const TrainingRun run = training_run(args);
  const train::PseudoGtDataset dataset(run.pseudogt);
  const train::TrainingConfig config = training_config(args, dataset, run.pseudogt);
  const Mesh template_mesh = make_template_sphere(config.generator.template_rings);
  train::GanTrainer trainer(config, dataset, template_mesh, uint64_t(run.seed));
  start_or_resume(trainer, run, args.has("resume"));
  if (!run.quiet) {
    std::cerr << "meshinv train: " << config.name << " configuration, " << dataset.size()
              << " pseudo-GT items, generator " << trainer.generator().generator().parameter_count()
              << " parameters, UV Ds " << trainer.uv_discriminators().parameter_count()
              << ", PatchGAN " << trainer.patch_discriminator().parameter_count()
              << ", from iteration " << trainer.iteration() << "\n";
  }

  ProgressBar progress("train", run.iterations, run.quiet);
  ProgressNote note;
  while (trainer.iteration() < run.iterations) {
    cli_cancellation().throw_if_requested();
    const train::IterationLog l = trainer.step();
    check_finite(l, run.checkpoint);
    note.record(l);
    progress.update(int(trainer.iteration()), note.text(trainer.timings()));
    if (trainer.iteration() % run.every == 0 || trainer.iteration() == run.iterations) {
      write_products(trainer, run, dataset.size(), template_mesh);
    }
  }
  trainer.save_model(run.output);
  if (!run.quiet) {
    std::cout << "wrote " << run.output << " (averaged generator after " << trainer.iteration()
              << " iterations); curves, samples and report in " << run.work << "\n";
  }
  return 0;
}

}  // namespace meshinv::cli
