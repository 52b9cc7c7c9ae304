#pragma once
// The run of a `meshinv reconstruct --batch` list (batch_list.h): the rows of one shard (k mod N
// = i) that are not done yet (their folder holds a finished reconstruction), one job each
// (reconstruction_job.h). Resumable: a rerun skips the finished items. An item's failure of any
// kind (a bad row, bad input, out of memory) is reported and the batch goes on; only a
// cancellation ends it.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "core/reconstruction/batch_list.h"
#include "core/reconstruction/reconstruction_job.h"
#include "core/scaleout/shard.h"

namespace meshinv::reconstruction {

struct BatchCounts {
  int done = 0, skipped = 0, failed = 0;
};

// What the caller shows. `item`: the row's index in the list (0 = the first row).
struct BatchEvents {
  std::function<void(size_t item, const BatchRow& row, const JobOutcome& outcome)> finished;
  // `what` names the item ("item 3 (list.csv row 4)", "item 3 (photo.png)"), `reason` the
  // problem, with the user's paths.
  std::function<void(const std::string& what, const std::string& reason)> failed;
};

// Throws Cancelled when `control` asks for it (the item in progress leaves nothing behind).
BatchCounts run_batch(ReconstructionMethod& method, const std::string& list,
                      const std::vector<BatchRow>& rows, const ReconstructionOutputOptions& output,
                      scaleout::Shard shard, const JobControl& control,
                      const BatchEvents& events);

}  // namespace meshinv::reconstruction
