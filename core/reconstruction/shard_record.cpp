#include "core/reconstruction/shard_record.h"

#include <fstream>

#include "core/reconstruction/file_hash.h"
#include "geometry/atomic_output.h"
#include "geometry/error.h"
#include "geometry/process_tag.h"

namespace meshinv::reconstruction {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

Json failure_json(const BatchFailure& failure) {
  return {{"item", failure.item},
          {"row", failure.row},
          {"photo", failure.photo},
          {"reason", failure.reason}};
}

// The record's fields; nlohmann's type errors name the key, the caller names the file.
ShardRecord record_from_json(const Json& json) {
  ShardRecord record;
  record.list = json.at("list").get<std::string>();
  record.list_path = json.at("list_path").get<std::string>();
  record.list_hash = json.at("list_fnv1a64").get<std::string>();
  // A record names its shard as i/N; "slurm" or any other text is refused like a bad --shard.
  record.shard = scaleout::parse_shard(json.at("shard").get<std::string>(),
                                       [](const std::string&) { return std::nullopt; });
  record.host = json.at("host").get<std::string>();
  record.counts.done = json.at("done").get<int>();
  record.counts.skipped = json.at("skipped").get<int>();
  record.counts.failed = json.at("failed").get<int>();
  for (const Json& failure : json.at("failures")) {
    record.counts.failures.push_back(
        {failure.at("item").get<size_t>(), failure.at("row").get<int>(),
         failure.at("photo").get<std::string>(), failure.at("reason").get<std::string>()});
  }
  record.wall_seconds = json.at("wall_seconds").get<double>();
  return record;
}

}  // namespace

ShardRecord make_shard_record(const std::string& list, scaleout::Shard shard,
                              const BatchCounts& counts, double wall_seconds) {
  return {list,
          fs::absolute(list).lexically_normal().string(),
          file_hash(list),
          shard,
          host_name(),
          counts,
          wall_seconds};
}

fs::path shard_record_path(const fs::path& output, scaleout::Shard shard) {
  return output / "shards" / (shard.record_name() + ".json");
}

Json shard_record_json(const ShardRecord& record) {
  Json failures = Json::array();
  for (const BatchFailure& failure : record.counts.failures) {
    failures.push_back(failure_json(failure));
  }
  return {{"list", record.list},
          {"list_path", record.list_path},
          {"list_fnv1a64", record.list_hash},
          {"shard", record.shard.name()},
          {"host", record.host},
          {"done", record.counts.done},
          {"skipped", record.counts.skipped},
          {"failed", record.counts.failed},
          {"failures", failures},
          {"wall_seconds", record.wall_seconds}};
}

void write_shard_record(const fs::path& output, const ShardRecord& record) {
  const fs::path path = shard_record_path(output, record.shard);
  fs::create_directories(path.parent_path());
  StagedOutput file;
  {
    std::ofstream out(file.stage(path.string()));
    out << shard_record_json(record).dump(2) << "\n";
    if (!out) throw file_error(path.string(), "cannot be written");
  }
  file.commit();
}

ShardRecord read_shard_record(const fs::path& path) {
  std::ifstream in(path);
  const Json json = Json::parse(in, nullptr, false);
  if (!in.is_open() || json.is_discarded() || !json.is_object()) {
    throw file_error(path.string(), "is not a shard record (not JSON)");
  }
  try {
    return record_from_json(json);
  } catch (const std::exception& error) {
    throw file_error(path.string(), std::string("is not a shard record: ") + error.what());
  }
}

}  // namespace meshinv::reconstruction
