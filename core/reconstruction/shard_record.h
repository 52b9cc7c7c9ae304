#pragma once
// What one `meshinv reconstruct --batch` run (one shard, issue 21) did:
// `OUT/shards/<i>-of-<N>.json`, written atomically at the run's end. Each shard writes only its own
// file, so the tasks of a Slurm array never race on one; `meshinv reconstruct join` reads them all
// (batch_join.h).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "core/reconstruction/batch_run.h"
#include "core/scaleout/shard.h"

namespace meshinv::reconstruction {

struct ShardRecord {
  std::string list;       // the list's path as the command was given it
  std::string list_path;  // absolute and normal: the file join reads and compares
  std::string list_hash;  // file_hash() of the list: one edited between shards is another batch
  scaleout::Shard shard;
  std::string host;  // host_name() of the machine that ran it
  BatchCounts counts;
  double wall_seconds = 0;
};

// The record of a finished run of `list` (hashed here) as shard `shard` on this host. Throws
// meshinv::Error naming the list if it cannot be read.
ShardRecord make_shard_record(const std::string& list, scaleout::Shard shard,
                              const BatchCounts& counts, double wall_seconds);

// `output`/shards/<i>-of-<N>.json.
std::filesystem::path shard_record_path(const std::filesystem::path& output, scaleout::Shard shard);

nlohmann::ordered_json shard_record_json(const ShardRecord& record);

// Writes the record to shard_record_path (creating the folders), replacing an earlier run's of the
// same shard. Throws meshinv::Error naming the file that could not be written.
void write_shard_record(const std::filesystem::path& output, const ShardRecord& record);

// Throws meshinv::Error naming `path` when it is no shard record (not JSON, a key missing or of
// the wrong type, a shard that is not i/N).
ShardRecord read_shard_record(const std::filesystem::path& path);

}  // namespace meshinv::reconstruction
