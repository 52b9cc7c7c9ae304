#include "core/reconstruction/batch_run.h"

#include <new>

#include "core/reconstruction/batch_report.h"
#include "core/reconstruction/shard_record.h"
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
    const auto fail = [&](const std::string& what, const std::string& reason) {
      ++counts.failed;
      counts.failures.push_back({k, row.row, row.photo, reason});
      events.failed(what, reason);
    };
    if (!row.error.empty()) {
      fail(item + " (" + list + " row " + std::to_string(row.row) + ")", row.error);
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
      const bool memory = dynamic_cast<const std::bad_alloc*>(&error) != nullptr;
      fail(item + " (" + row.photo + ")", memory ? "out of memory" : with_user_paths(error.what()));
    }
  }
  return counts;
}

std::filesystem::path record_batch_run(const std::string& list, const std::vector<BatchRow>& rows,
                                       const std::filesystem::path& output, scaleout::Shard shard,
                                       const BatchCounts& counts, double wall_seconds) {
  const ShardRecord record = make_shard_record(list, shard, counts, wall_seconds);
  write_shard_record(output, record);
  if (!shard.whole()) return {};
  return write_batch_report(output, batch_report_json(list, rows, output, {record}, shard.count));
}

}  // namespace meshinv::reconstruction
