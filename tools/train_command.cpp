// meshinv train: GAN pre-training of the generator on a pseudo-GT set (core/train), with
// checkpoints and exact resume, a progress bar, loss curves, sample grids and a JSON report; the
// final model is the averaged generator in the format `generate` and `reconstruct` load.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "core/reconstruction/loss_curves_svg.h"
#include "core/train/gan_trainer.h"
#include "core/train/sample_grid.h"
#include "geometry/atomic_output.h"
#include "geometry/error.h"
#include "geometry/template_sphere.h"
#include "tools/arguments.h"
#include "tools/cancellation_signals.h"
#include "tools/commands.h"

namespace meshinv::cli {
namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;
using reconstruction::curves_svg;
using reconstruction::CurveSeries;

constexpr int kDefaultIterations = 30000;
constexpr int kDefaultCheckpointEvery = 500;
constexpr int kCurveWindow = 25;  // iterations per point of the plotted moving averages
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

// Moving averages of one log column over the iterations where it is defined.
CurveSeries averaged(const std::vector<train::IterationLog>& log, const std::string& name,
                     const std::string& colour, bool generator_steps,
                     double train::IterationLog::*field) {
  CurveSeries series{name, colour, {}};
  double sum = 0;
  int count = 0;
  for (const train::IterationLog& l : log) {
    if (l.generator_step != generator_steps) continue;
    sum += l.*field;
    ++count;
    if (count == kCurveWindow) {
      series.points.emplace_back(double(l.iteration), sum / count);
      sum = 0, count = 0;
    }
  }
  return series;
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

std::string training_curves_svg(const std::vector<train::IterationLog>& log) {
  using L = train::IterationLog;
  std::vector<CurveSeries> series = {
      averaged(log, "UV D real", "#1f77b4", false, &L::uv_real),
      averaged(log, "UV D fake", "#ff7f0e", false, &L::uv_fake),
      averaged(log, "patch D real", "#2ca02c", false, &L::patch_real),
      averaged(log, "patch D fake", "#d62728", false, &L::patch_fake),
      averaged(log, "G uv", "#9467bd", true, &L::generator_uv),
      averaged(log, "G patch", "#8c564b", true, &L::generator_patch),
  };
  return curves_svg(series, {},
                    "iteration (means over " + std::to_string(kCurveWindow) + " steps of a kind)",
                    false);
}

class ProgressBar {
 public:
  ProgressBar(bool quiet, int64_t total) : quiet_(quiet), tty_(::isatty(2) != 0), total_(total) {}
  void operator()(const train::IterationLog& l, double images_per_second, bool force) {
    if (quiet_) return;
    const auto now = std::chrono::steady_clock::now();
    if (!force && now - last_ < std::chrono::milliseconds(tty_ ? 200 : 30000)) return;
    last_ = now;
    constexpr int kBar = 30;
    const int64_t done = l.iteration + 1;
    const int filled = int(kBar * done / std::max<int64_t>(1, total_));
    std::fprintf(stderr, "%strain [%s%s] %lld/%lld  D uv %.3f/%.3f  G uv %.3f  %.2f img/s%s",
                 tty_ ? "\r" : "", std::string(size_t(filled), '#').c_str(),
                 std::string(size_t(kBar - filled), '.').c_str(), (long long)done,
                 (long long)total_, last_d_real_, last_d_fake_, last_g_, images_per_second,
                 tty_ && done < total_ ? "" : "\n");
    std::fflush(stderr);
  }
  void record(const train::IterationLog& l) {
    if (l.generator_step) {
      last_g_ = l.generator_uv;
    } else {
      last_d_real_ = l.uv_real, last_d_fake_ = l.uv_fake;
    }
  }

 private:
  bool quiet_, tty_;
  int64_t total_;
  double last_d_real_ = 0, last_d_fake_ = 0, last_g_ = 0;
  std::chrono::steady_clock::time_point last_{};
};

Json timings_json(const train::TrainingTimings& t) {
  const double images = double(std::max<int64_t>(1, t.generated_images));
  Json seconds_per_image = {{"data", t.data / images},
                            {"generator_forward", t.generator_forward / images},
                            {"generator_backward", t.generator_backward / images},
                            {"uv_discriminators_forward", t.uv_forward / images},
                            {"uv_discriminators_backward", t.uv_backward / images},
                            {"render", t.render / images},
                            {"render_backward", t.render_backward / images},
                            {"patch_discriminator_forward", t.patch_forward / images},
                            {"patch_discriminator_backward", t.patch_backward / images},
                            {"optimiser", t.optimiser / images}};
  return {{"generated_images", t.generated_images},
          {"seconds", t.total()},
          {"images_per_second", t.total() > 0 ? double(t.generated_images) / t.total() : 0.0},
          {"seconds_per_image", seconds_per_image}};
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
  const std::string pseudogt = args.require("pseudogt");
  const std::string output = args.require("output");
  const std::string work = args.get("work").value_or(output + ".training");
  const int iterations = args.get_int("iterations", kDefaultIterations);
  const int every = args.get_int("checkpoint-every", kDefaultCheckpointEvery);
  const int seed = args.get_int("seed", 0);
  if (iterations < 1) throw Error("option --iterations must be at least 1");
  if (every < 1) throw Error("option --checkpoint-every must be at least 1");
  if (seed < 0) throw Error("option --seed must be non-negative");

  const train::PseudoGtDataset dataset(pseudogt);
  train::TrainingConfig config =
      train::training_config(args.get("config").value_or("small"), dataset.class_count());
  config.batch_size = args.get_int("batch", config.batch_size);
  if (config.batch_size < 1) throw Error("option --batch must be at least 1");
  const std::optional<int> fitted_rings = pseudogt_template_rings(pseudogt);
  config.generator.template_rings = args.get_int("rings", fitted_rings.value_or(config.generator.template_rings));
  if (fitted_rings && *fitted_rings != config.generator.template_rings) {
    throw file_error((fs::path(pseudogt) / "report.json").string(),
                     "the pseudo-GT meshes were fitted on the " + std::to_string(*fitted_rings) +
                         "-ring template; --rings " + std::to_string(config.generator.template_rings) +
                         " would train on another");
  }
  const Mesh template_mesh = make_template_sphere(config.generator.template_rings);

  train::GanTrainer trainer(config, dataset, template_mesh, uint64_t(seed));
  const std::string checkpoint = (fs::path(work) / "checkpoint.safetensors").string();
  if (args.has("resume") && !fs::exists(checkpoint)) {
    throw file_error(checkpoint, "no checkpoint to resume from (train without --resume first)");
  }
  fs::create_directories(work);
  if (args.has("resume")) {
    trainer.load_checkpoint(checkpoint);
    if (trainer.iteration() > iterations) {
      throw file_error(checkpoint, "the checkpoint is at iteration " +
                                       std::to_string(trainer.iteration()) +
                                       ", past --iterations " + std::to_string(iterations));
    }
  } else if (fs::exists(checkpoint)) {
    throw file_error(checkpoint,
                     "a checkpoint exists: give --resume to continue it, or another "
                     "--work folder");
  }
  if (!args.has("quiet")) {
    std::cerr << "meshinv train: " << config.name << " configuration, " << dataset.size()
              << " pseudo-GT items, generator " << trainer.generator().generator().parameter_count()
              << " parameters, UV Ds " << trainer.uv_discriminators().parameter_count()
              << ", PatchGAN " << trainer.patch_discriminator().parameter_count()
              << ", from iteration " << trainer.iteration() << "\n";
  }

  const auto write_products = [&]() {
    trainer.save_checkpoint(checkpoint);
    write_text((fs::path(work) / "log.csv").string(), train::training_log_csv(trainer.log()));
    write_text((fs::path(work) / "loss_curves.svg").string(), training_curves_svg(trainer.log()));
    train::SampleGridOptions grid;
    grid.seed = kGridSeed;
    grid.truncation = train::kSampleTruncation;
    char name[64];
    std::snprintf(name, sizeof name, "samples_%07lld.png", (long long)trainer.iteration());
    write_image((fs::path(work) / name).string(),
                train::sample_grid(trainer.average(), template_mesh, grid));
    Json report = {{"configuration", config.name},
                   {"pseudogt", pseudogt},
                   {"items", dataset.size()},
                   {"batch_size", config.batch_size},
                   {"seed", seed},
                   {"iteration", trainer.iteration()},
                   {"parameters",
                    {{"generator", trainer.generator().generator().parameter_count()},
                     {"uv_discriminators", trainer.uv_discriminators().parameter_count()},
                     {"patch_discriminator", trainer.patch_discriminator().parameter_count()}}},
                   {"this_run", timings_json(trainer.timings())}};
    write_text((fs::path(work) / "report.json").string(), report.dump(2) + "\n");
  };

  ProgressBar progress(args.has("quiet"), iterations);
  while (trainer.iteration() < iterations) {
    cli_cancellation().throw_if_requested();
    const train::IterationLog l = trainer.step();
    for (double v : {l.uv_real, l.uv_fake, l.patch_real, l.patch_fake, l.generator_uv,
                     l.generator_patch, l.flatness}) {
      if (!std::isfinite(v)) {
        throw Error("training diverged at iteration " + std::to_string(l.iteration) +
                    " (a loss is not finite); the last checkpoint is " + checkpoint);
      }
    }
    progress.record(l);
    const train::TrainingTimings& t = trainer.timings();
    const bool boundary = trainer.iteration() % every == 0 || trainer.iteration() == iterations;
    progress(l, t.total() > 0 ? double(t.generated_images) / t.total() : 0.0,
             boundary && trainer.iteration() == iterations);
    if (boundary) write_products();
  }
  trainer.save_model(output);
  if (!args.has("quiet")) {
    std::cout << "wrote " << output << " (averaged generator after " << trainer.iteration()
              << " iterations); curves, samples and report in " << work << "\n";
  }
  return 0;
}

}  // namespace meshinv::cli
