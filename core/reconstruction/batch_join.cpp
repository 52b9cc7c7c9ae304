#include "core/reconstruction/batch_join.h"

#include <algorithm>

#include "core/reconstruction/batch_list.h"
#include "core/reconstruction/batch_report.h"
#include "core/reconstruction/file_hash.h"
#include "core/reconstruction/shard_record.h"
#include "geometry/error.h"

namespace meshinv::reconstruction {
namespace {

namespace fs = std::filesystem;

struct RecordFile {
  fs::path path;
  ShardRecord record;
};

// The records in OUT/shards/, by file name; temporary files of a record being written (hidden,
// atomic_output.h) are not records yet.
std::vector<RecordFile> read_records(const fs::path& output) {
  const fs::path folder = output / "shards";
  std::vector<fs::path> paths;
  if (fs::is_directory(folder)) {
    for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
      const std::string name = entry.path().filename().string();
      if (entry.path().extension() == ".json" && name[0] != '.') paths.push_back(entry.path());
    }
  }
  if (paths.empty()) {
    throw Error(folder.string() + " holds no shard records: run `meshinv reconstruct --batch LIST" +
                " --shard i/N -o " + output.string() + "` first");
  }
  std::sort(paths.begin(), paths.end());
  std::vector<RecordFile> records;
  records.reserve(paths.size());
  for (const fs::path& path : paths) records.push_back({path, read_shard_record(path)});
  return records;
}

std::string describe(const ShardRecord& record) {
  return "shard " + record.shard.name() + " of " + record.list + " (fnv1a64 " + record.list_hash +
         ")";
}

// Refuses records of two batches, or two of one shard.
void check_one_batch(const std::vector<RecordFile>& records) {
  const RecordFile& first = records.front();
  for (size_t k = 1; k < records.size(); ++k) {
    const RecordFile& other = records[k];
    const ShardRecord &a = first.record, &b = other.record;
    if (a.list_path != b.list_path || a.list_hash != b.list_hash ||
        a.shard.count != b.shard.count) {
      throw Error(first.path.string() + " and " + other.path.string() +
                  " are shards of different batches (" + describe(a) + ", " + describe(b) +
                  "): keep the records of one list run with one N in " +
                  first.path.parent_path().string());
    }
    for (size_t j = 0; j < k; ++j) {
      if (records[j].record.shard.index == b.shard.index) {
        throw Error(records[j].path.string() + " and " + other.path.string() + " both hold shard " +
                    b.shard.name());
      }
    }
  }
}

// The list as the shards named it when that still names the same file from here (item photos
// then read as in the shards' messages), else its absolute path. Throws when it changed since.
std::string list_to_read(const ShardRecord& record) {
  const bool same = fs::absolute(record.list).lexically_normal().string() == record.list_path;
  std::string list = same ? record.list : record.list_path;
  if (file_hash(list) != record.list_hash) {
    throw Error(list + " changed since its shards ran (its items may have moved): rerun them");
  }
  return list;
}

}  // namespace

JoinedBatch join_batch(const fs::path& output, bool allow_missing) {
  const std::vector<RecordFile> files = read_records(output);
  check_one_batch(files);
  const ShardRecord& first = files.front().record;
  std::vector<ShardRecord> records;
  std::vector<int> present;
  for (const RecordFile& file : files) {
    records.push_back(file.record);
    present.push_back(file.record.shard.index);
  }
  JoinedBatch joined;
  joined.missing = scaleout::missing_shards(first.shard.count, present);
  if (!joined.missing.empty() && !allow_missing) {
    throw Error("shards " + scaleout::shard_names(joined.missing) + " of " + first.list +
                " have no record in " + (output / "shards").string() +
                ": run them (--shard i/N), or join with --allow-missing (their items are "
                "then pending)");
  }
  const std::vector<BatchRow> rows = read_batch_list(list_to_read(first), output);
  joined.report = batch_report_json(first.list, rows, output, records, first.shard.count);
  joined.report_path = write_batch_report(output, joined.report);
  return joined;
}

}  // namespace meshinv::reconstruction
