#include "core/evaluation/evaluation_shards.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>

#include "core/dataset/dataset_manifest.h"
#include "core/evaluation/evaluation_report.h"
#include "core/evaluation/item_record.h"
#include "geometry/atomic_output.h"
#include "geometry/error.h"

namespace meshinv::evaluation {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

// The header fields that make two shards parts of one run; the rest (counts, this run, FID)
// differ by shard.
constexpr const char* kRunFields[] = {"method", "manifest", "model", "options", "no_prior"};

struct ShardRecord {
  std::string path;
  Json json;
};

std::vector<ShardRecord> read_shard_records(const fs::path& folder) {
  std::vector<ShardRecord> records;
  if (fs::is_directory(folder)) {
    for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
      const std::string name = entry.path().filename().string();
      if (entry.path().extension() != ".json" || name.front() == '.') continue;
      records.push_back({entry.path().string(), read_json_object(entry.path().string())});
    }
  }
  if (records.empty()) {
    throw file_error(folder.string(),
                     "no shard record (<i>-of-<N>.json) to join: run "
                     "`meshinv evaluate --shard i/N -o` into this folder first");
  }
  std::sort(records.begin(), records.end(), [](const ShardRecord& a, const ShardRecord& b) {
    return a.json.value("index", 0) < b.json.value("index", 0);
  });
  return records;
}

// Throws unless every record is of the first one's run.
void check_one_run(const std::vector<ShardRecord>& records) {
  const ShardRecord& first = records.front();
  for (const ShardRecord& record : records) {
    const auto differ = [&](const Json& a, const Json& b, const std::string& field) {
      if (a == b) return;
      throw Error("shard records " + first.path + " and " + record.path +
                  " are of different runs: their " + field + " differ (" + a.dump() + " vs " +
                  b.dump() + "); join the shards of one run");
    };
    differ(first.json.value("count", 0), record.json.value("count", 0), "shard counts");
    differ(first.json.value("fid_weights", Json()), record.json.value("fid_weights", Json()),
           "Inception weights");
    for (const char* field : kRunFields) {
      differ(first.json["header"].value(field, Json()), record.json["header"].value(field, Json()),
             field);
    }
  }
}

// The header of the joined report: the run's fields, the FID, the row counts, and what the
// shards did together.
Json joined_header(const std::vector<ShardRecord>& records, const Json& fid, size_t rows,
                   int pending, const std::vector<std::string>& shards) {
  Json header = records.front().json["header"];
  header["fid"] = fid;
  header["rows"] = rows;
  header["pending"] = pending;
  int evaluated = 0;
  size_t failed = 0;
  double seconds = 0;
  for (const ShardRecord& record : records) {
    const Json& run = record.json["header"]["this_run"];
    evaluated += run.value("evaluated", 0);
    failed += run.value("failed", size_t(0));
    seconds += run.value("seconds", 0.0);
  }
  header["this_run"] = {{"shard", "joined"},
                        {"shards", shards},
                        {"evaluated", evaluated},
                        {"failed", failed},
                        {"seconds", seconds}};
  return header;
}

}  // namespace

std::string shard_record_path(const std::string& output, scaleout::Shard shard) {
  return (fs::path(output) / "shards" / (shard.record_name() + ".json")).string();
}

void write_shard_record(const std::string& output, const RunSelection& selection,
                        const Json& header, const RunOutcome& outcome, const FidWeights* fid) {
  Json failures = Json::object();
  for (const auto& [id, reason] : outcome.failures) failures[id] = reason;
  const Json record = {{"shard", selection.shard.name()},
                       {"index", selection.shard.index},
                       {"count", selection.shard.count},
                       {"header", header},
                       {"fid_weights", fid ? fid->json() : Json()},
                       {"failures", failures}};
  const std::string path = shard_record_path(output, selection.shard);
  fs::create_directories(fs::path(path).parent_path());
  StagedOutput file;
  std::ofstream(file.stage(path)) << record.dump(2) << "\n";
  file.commit();
}

JoinedEvaluation join_evaluation_shards(const std::string& output, int grid_items,
                                        bool allow_missing) {
  const std::vector<ShardRecord> records = read_shard_records(fs::path(output) / "shards");
  check_one_run(records);
  JoinedEvaluation joined;
  const int count = records.front().json.value("count", 0);
  std::map<std::string, std::string> failures;
  std::vector<int> present;
  for (const ShardRecord& record : records) {
    const int index = record.json.value("index", -1);
    present.push_back(index);
    joined.shards.push_back(scaleout::Shard{index, count}.name());
    for (const auto& [id, reason] : record.json["failures"].items()) {
      failures[id] = reason.get<std::string>();
    }
  }
  joined.missing = scaleout::missing_shards(count, present);
  if (!joined.missing.empty() && !allow_missing) {
    throw file_error((fs::path(output) / "shards").string(),
                     "the records of shard(s) " + scaleout::shard_names(joined.missing) +
                         " are missing: run them (resume skips their finished items), or join "
                         "with --allow-missing to report their rows as pending");
  }
  const Json& header = records.front().json["header"];
  const Json& options = header["options"];
  const std::vector<dataset::DatasetRow> rows =
      select_rows(dataset::read_dataset_manifest(header.value("manifest", "")),
                  dataset::parse_split(options.value("split", "val")), options.value("limit", 0));
  const std::string items_folder = (fs::path(output) / "items").string();
  joined.done = collect_done_rows(rows, items_folder, failures, grid_items);
  const Json& weights = records.front().json["fid_weights"];
  const FidWeights fid = weights.is_null() ? FidWeights{} : FidWeights::from_json(weights);
  const Json fid_section =
      fid_report(weights.is_null() ? nullptr : &fid, joined.done.records, items_folder);
  joined.report = evaluation_report_json(
      joined_header(records, fid_section, rows.size(), joined.done.pending, joined.shards),
      joined.done.records, joined.done.skipped);
  write_evaluation_report(output, joined.report, joined.done.grid);
  return joined;
}

}  // namespace meshinv::evaluation
