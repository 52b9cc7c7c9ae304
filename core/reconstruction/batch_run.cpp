#include "core/reconstruction/batch_run.h"

#include <new>

#include "geometry/error.h"
#include "geometry/user_paths.h"

namespace meshinv::reconstruction {
namespace {

// The job of a list row.
ReconstructionJob batch_job(const BatchRow& row) {
  ReconstructionJob job;
  job.photo = row.photo;
  job.mask = row.mask;
  if (row.camera) job.camera = JobCamera::from_file(CameraFrame::crop, *row.camera);
  job.class_index = row.class_index;
  job.class_source = "the class column";
  job.output = row.output;
  return job;
}

}  // namespace

BatchCounts run_batch(ReconstructionMethod& method, const std::string& list,
                      const std::vector<BatchRow>& rows, const ReconstructionOutputOptions& output,
                      scaleout::Shard shard, const JobControl& control,
                      const BatchEvents& events) {
  const FolderContents contents = reconstruction_folder_contents();
  BatchCounts counts;
  for (size_t k = size_t(shard.index); k < rows.size(); k += size_t(shard.count)) {
    control.cancellation.throw_if_requested();
    const BatchRow& row = rows[k];
    const std::string item = "item " + std::to_string(k);
    if (!row.error.empty()) {
      ++counts.failed;
      events.failed(item + " (" + list + " row " + std::to_string(row.row) + ")", row.error);
      continue;
    }
    if (holds_finished_output(row.output, contents)) {
      ++counts.skipped;
      continue;
    }
    try {
      const JobOutcome outcome = run_reconstruction_job(method, batch_job(row), output, control);
      ++counts.done;
      events.finished(k, row, outcome);
    } catch (const Cancelled&) {
      throw;
    } catch (const std::exception& error) {
      ++counts.failed;
      const bool memory = dynamic_cast<const std::bad_alloc*>(&error) != nullptr;
      events.failed(item + " (" + row.photo + ")",
                    memory ? "out of memory" : with_user_paths(error.what()));
    }
  }
  return counts;
}

}  // namespace meshinv::reconstruction
