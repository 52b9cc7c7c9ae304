#include "core/train/training_run.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/scaleout/rank_agreement.h"
#include "core/train/sample_grid.h"
#include "core/train/training_report.h"
#include "geometry/atomic_output.h"
#include "geometry/error.h"
#include "geometry/image_io.h"

namespace meshinv::train {
namespace {

namespace fs = std::filesystem;

constexpr uint64_t kGridSeed = 2022;

void write_text(const std::string& path, const std::string& text) {
  StagedOutput staged;
  const std::string temporary = staged.stage(path);
  std::ofstream out(temporary, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw file_error(path, "cannot write");
  staged.commit();
}

// The checkpoint and, beside it, the loss log, curves, this iteration's sample grid and the report.
void write_products(GanTrainer& trainer, const TrainingRunSettings& settings, int items,
                    const Mesh& template_mesh) {
  trainer.save_checkpoint(checkpoint_path(settings.work));
  const fs::path work(settings.work);
  write_text((work / "log.csv").string(), training_log_csv(trainer.log()));
  write_text((work / "loss_curves.svg").string(),
             plot::training_curves_svg(training_losses(trainer.log())));
  SampleGridOptions grid;
  grid.seed = kGridSeed;
  grid.truncation = kSampleTruncation;
  char name[64];
  std::snprintf(name, sizeof name, "samples_%07lld.png", (long long)trainer.iteration());
  write_image((work / name).string(), sample_grid(trainer.average(), template_mesh, grid));
  write_text((work / "report.json").string(),
             training_report_json(trainer, {settings.pseudogt, items, settings.seed}));
}

void check_finite(const IterationLog& l, const std::string& checkpoint) {
  for (double v : {l.uv_real, l.uv_fake, l.patch_real, l.patch_fake, l.generator_uv,
                   l.generator_patch, l.flatness}) {
    if (!std::isfinite(v)) {
      throw Error("training diverged at iteration " + std::to_string(l.iteration) +
                  " (a loss is not finite); the last checkpoint is " + checkpoint);
    }
  }
}

}  // namespace

std::string checkpoint_path(const std::string& work) {
  return (fs::path(work) / "checkpoint.safetensors").string();
}

plot::TrainingLosses training_losses(const std::vector<IterationLog>& log) {
  plot::TrainingLosses losses;
  for (const IterationLog& l : log) {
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

void start_or_resume(GanTrainer& trainer, const TrainingRunSettings& settings) {
  const std::string checkpoint = checkpoint_path(settings.work);
  if (settings.resume && !fs::exists(checkpoint)) {
    throw file_error(checkpoint, "no checkpoint to resume from (train without --resume first)");
  }
  fs::create_directories(settings.work);
  if (settings.resume) {
    trainer.load_checkpoint(checkpoint);
    if (trainer.iteration() > settings.iterations) {
      throw file_error(checkpoint,
                       "the checkpoint is at iteration " + std::to_string(trainer.iteration()) +
                           ", past --iterations " + std::to_string(settings.iterations));
    }
  } else if (fs::exists(checkpoint)) {
    throw file_error(checkpoint,
                     "a checkpoint exists: give --resume to continue it, or another "
                     "--work folder");
  }
}

void run_training(GanTrainer& trainer, const TrainingRunSettings& settings, int items,
                  const Mesh& template_mesh,
                  const std::function<void(const IterationLog&)>& on_iteration) {
  const bool writes = trainer.communicator().rank() == 0;
  while (trainer.iteration() < settings.iterations) {
    // All ranks stop at the same iteration: one that stopped alone would leave the others
    // waiting in a sum (Slurm's scancel signals every rank, each sees it in its own time).
    if (!scaleout::ranks_where(trainer.communicator(), settings.cancellation.requested()).empty()) {
      throw Cancelled();
    }
    const IterationLog l = trainer.step();
    check_finite(l, checkpoint_path(settings.work));
    on_iteration(l);
    if (writes && (trainer.iteration() % settings.checkpoint_every == 0 ||
                   trainer.iteration() == settings.iterations)) {
      write_products(trainer, settings, items, template_mesh);
    }
  }
  if (writes) trainer.save_model(settings.output);
}

std::string run_description(GanTrainer& trainer, const TrainingConfig& config,
                            const PseudoGtDataset& dataset) {
  std::ostringstream line;
  line << config.name << " configuration, " << dataset.size() << " pseudo-GT items, generator "
       << trainer.generator().generator().parameter_count() << " parameters, UV Ds "
       << trainer.uv_discriminators().parameter_count() << ", PatchGAN "
       << trainer.patch_discriminator().parameter_count() << ", from iteration "
       << trainer.iteration();
  const int ranks = trainer.communicator().size();
  if (ranks > 1) {
    line << ", " << ranks << " ranks sharing each batch of " << config.batch_size << " ("
         << config.batch_size / ranks;
    if (config.batch_size % ranks != 0) line << "–" << config.batch_size / ranks + 1;
    line << " samples each)";
  }
  return line.str();
}

}  // namespace meshinv::train
