#pragma once
// `meshinv reconstruct join OUT`: the batch report (batch_report.h) of a list run as shards, say
// the tasks of a Slurm array, from the shard records in OUT/shards/ (shard_record.h). Run after the
// last shard (`sbatch --dependency=afterany:<array job>`); equal to the report an unsharded run of
// the list writes, timings, hosts and the shard list apart.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/scaleout/shard.h"

namespace meshinv::reconstruction {

struct JoinedBatch {
  nlohmann::ordered_json report;
  std::filesystem::path report_path;     // OUT/batch_report.json
  std::vector<scaleout::Shard> missing;  // shards without a record (only with allow_missing)
};

// Reads OUT/shards/*.json, checks that they are shards of one batch (the same list, unchanged
// since, and the same N), and writes OUT/batch_report.json and .md. Throws meshinv::Error naming
// the files when there are none, when two belong to different batches or name the same shard,
// and, unless `allow_missing` (their items are then pending), naming the shards without a record.
JoinedBatch join_batch(const std::filesystem::path& output, bool allow_missing);

}  // namespace meshinv::reconstruction
