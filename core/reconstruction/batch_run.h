#pragma once
// The run of a `meshinv reconstruct --batch` list (batch_list.h): the rows of one shard (k mod N
// = i) that are not done yet (their folder holds a finished reconstruction), one job each
// (reconstruction_job.h). Resumable: a rerun skips the finished items. An item's failure of any
// kind (a bad row, bad input, out of memory) is reported and the batch goes on; only a
// cancellation ends it.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/reconstruction/batch_list.h"
#include "core/reconstruction/reconstruction_job.h"
#include "core/scaleout/shard.h"

namespace meshinv::reconstruction {

// An item that failed: its index in the list, its list row, its photo (empty for a row without
// one) and why, with the user's paths.
struct BatchFailure {
  size_t item = 0;
  int row = 0;
  std::string photo, reason;
};

// `skipped`: already done by an earlier run. `failed` = failures.size().
struct BatchCounts {
  int done = 0, skipped = 0, failed = 0;
  std::vector<BatchFailure> failures;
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

// The end of a run that was not cancelled: writes its shard record (shard_record.h) and, when the
// run is the whole list (N = 1), the batch report (batch_report.h) into `output`. Shards of a
// larger N leave the report to `meshinv reconstruct join`: they would race on one file. Returns
// the report's path, or an empty one for a shard.
std::filesystem::path record_batch_run(const std::string& list, const std::vector<BatchRow>& rows,
                                       const std::filesystem::path& output, scaleout::Shard shard,
                                       const BatchCounts& counts, double wall_seconds);

}  // namespace meshinv::reconstruction
