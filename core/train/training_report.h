#pragma once
// The report.json of a training run, which `meshinv train` rewrites at every checkpoint: the
// configuration, the pseudo-GT set as the user named it (never made absolute, so a report made
// from the repository names it relative to the repository), the iteration, the networks' sizes
// and this run's throughput by component; in a data-parallel run also the rank count, the
// throughput per rank and rank 0's communication (the sums over the ranks).
#include <string>

#include "core/train/gan_trainer.h"

namespace meshinv::train {

struct TrainingRunFacts {
  std::string pseudogt;  // the pseudo-GT folder, as given
  int items = 0;         // usable items of the set
  int seed = 0;
};

// JSON text, two-space indented, ending in a newline.
std::string training_report_json(GanTrainer& trainer, const TrainingRunFacts& run);

}  // namespace meshinv::train
