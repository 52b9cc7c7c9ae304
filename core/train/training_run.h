#pragma once
// The run of `meshinv train`: start fresh or resume from the work folder's checkpoint, step the
// trainer to the requested iteration, stop at the first non-finite loss, and at every checkpoint
// (and at the end) write the checkpoint with, beside it, the loss log, the loss curves, the
// iteration's sample grid and the report; finally the averaged generator as the model. Apart from
// meshinv::core because it draws the curves through meshinv::plot. In a data-parallel run every
// rank trains, rank 0 alone writes (the ranks hold the same state).
#include <functional>
#include <string>
#include <vector>

#include "core/plot/training_curves_svg.h"
#include "core/train/gan_trainer.h"
#include "geometry/cancellation.h"

namespace meshinv::train {

struct TrainingRunSettings {
  std::string pseudogt;  // the set's folder, as given (for the report)
  std::string output;    // the model file
  std::string work;      // checkpoint, log, curves, samples and report
  int iterations = 0;    // train until this many iterations in total
  int checkpoint_every = 0;
  int seed = 0;
  bool resume = false;
  Cancellation cancellation;  // polled before every iteration (by every rank, together)
};

// The checkpoint in `work`.
std::string checkpoint_path(const std::string& work);

// The log's losses as plain series per step kind, for the plot library.
plot::TrainingLosses training_losses(const std::vector<IterationLog>& log);

// Loads the work folder's checkpoint with `settings.resume`, else makes sure a fresh run
// overwrites none; creates the work folder. Throws meshinv::Error naming the checkpoint when
// there is none to resume, one not to overwrite, or one past `settings.iterations`.
void start_or_resume(GanTrainer& trainer, const TrainingRunSettings& settings);

// One line for the user: the configuration, the set's size, the networks' parameter counts, the
// iteration the run starts from, and with more than one rank the rank count and batch shares.
std::string run_description(GanTrainer& trainer, const TrainingConfig& config,
                            const PseudoGtDataset& dataset);

// Steps `trainer` to `settings.iterations`, calling `on_iteration` after each step (for the
// progress), writes the products at every checkpoint and at the end, then the model (on rank 0).
// `items` is the set's size (for the report). Throws meshinv::Error naming the last checkpoint when
// a loss is not finite, meshinv::Cancelled when cancelled (on any rank: then on every rank).
void run_training(GanTrainer& trainer, const TrainingRunSettings& settings, int items,
                  const Mesh& template_mesh,
                  const std::function<void(const IterationLog&)>& on_iteration);

}  // namespace meshinv::train
