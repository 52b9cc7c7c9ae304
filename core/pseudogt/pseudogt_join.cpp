#include "core/pseudogt/pseudogt_join.h"

#include <algorithm>
#include <fstream>
#include <regex>

#include "core/pseudogt/asset_shards.h"
#include "geometry/error.h"
#include "geometry/template_sphere.h"

namespace meshinv::pseudogt {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

struct ShardRecord {
  scaleout::Shard shard;
  fs::path report;  // SET/shards/<i>-of-<N>/report.json
  Json json;
};

constexpr size_t kNamedShards = 20;  // a message names at most this many missing shards

// The finished records in SET/shards/ (report.json is committed last), by count, then index.
std::vector<ShardRecord> find_records(const fs::path& set) {
  const fs::path folder = set / "shards";
  const Error none =
      file_error(folder.string(), "no shard record: run `meshinv pseudogt MANIFEST -o " +
                                      set.string() + " --shard i/N` for every i first");
  if (!fs::is_directory(folder)) throw none;
  static const std::regex name("([0-9]{1,9})-of-([0-9]{1,9})");
  std::vector<ShardRecord> records;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
    std::smatch m;
    const std::string base = entry.path().filename().string();
    if (!std::regex_match(base, m, name) || !fs::is_regular_file(entry.path() / "report.json")) {
      continue;
    }
    const scaleout::Shard shard{std::stoi(m[1]), std::stoi(m[2])};
    if (shard.index < shard.count) records.push_back({shard, entry.path() / "report.json", {}});
  }
  if (records.empty()) throw none;
  std::sort(records.begin(), records.end(), [](const ShardRecord& a, const ShardRecord& b) {
    return std::make_pair(a.shard.count, a.shard.index) <
           std::make_pair(b.shard.count, b.shard.index);
  });
  return records;
}

// One shard count (records of another are a stale run's), and every shard of it.
void check_complete(const std::vector<ShardRecord>& records, const fs::path& set) {
  const int count = records.back().shard.count;
  if (records.front().shard.count != count) {
    std::string names;
    for (const ShardRecord& r : records) {
      names += (names.empty() ? "" : ", ") + r.report.parent_path().filename().string();
    }
    throw file_error((set / "shards").string(),
                     "holds the records of runs with different shard counts (" + names +
                         "): remove the other runs' records");
  }
  std::vector<int> present;
  for (const ShardRecord& r : records) present.push_back(r.shard.index);
  const std::vector<scaleout::Shard> missing = scaleout::missing_shards(count, present);
  if (!missing.empty()) {
    throw file_error((set / "shards").string(),
                     "missing shard" + std::string(missing.size() > 1 ? "s " : " ") +
                         scaleout::shard_names(missing, kNamedShards) +
                         " (no finished record): run them with --shard i/" + std::to_string(count) +
                         ", then join again");
  }
}

Json read_report(const ShardRecord& r) {
  std::ifstream in(r.report);
  Json json;
  try {
    json = Json::parse(in);
    const Json& shard = json.at("shard");
    if (shard.at("index").get<int>() == r.shard.index &&
        shard.at("count").get<int>() == r.shard.count) {
      return json;
    }
  } catch (const Json::exception& error) {
    throw file_error(r.report.string(), std::string("not a shard record: ") + error.what());
  }
  throw file_error(r.report.string(), "records another shard than its folder's name");
}

// What the shards of one run share: all but the figures, the timings, the threads and the index.
Json run_settings(Json report) {
  for (const char* key : {"summary", "items", "assets", "threads"}) report.erase(key);
  report["shard"].erase("index");
  return report;
}

std::string value_at(const Json& settings, const std::string& pointer) {
  const Json::json_pointer at(pointer);
  return settings.contains(at) ? settings.at(at).dump() : "none";
}

void check_same_options(const std::vector<ShardRecord>& records) {
  const Json first = run_settings(records.front().json);
  for (const ShardRecord& r : records) {
    const Json patch = Json::diff(first, run_settings(r.json));
    if (patch.empty()) continue;
    const std::string pointer = patch.front().at("path").get<std::string>();
    throw file_error(r.report.string(),
                     "made with other options than " + records.front().report.string() + " (" +
                         pointer.substr(1) + " " + value_at(run_settings(r.json), pointer) +
                         " against " + value_at(first, pointer) +
                         "): run every shard with the same options");
  }
}

// The settings and summary options the shards ran with, as their reports record them.
void read_run(const Json& report, const fs::path& set, int threads, PseudoGtSettings& s,
              SummaryOptions& options) {
  s.output = set;
  s.resolution = report.at("resolution").get<int>();
  const Json& fit = report.at("fit");
  s.shape_fit = parse_shape_fit(fit.at("shape_fit").get<std::string>());
  s.fit.iterations = fit.at("iterations").get<int>();
  s.fit.fit_size = fit.at("fit_size").get<int>();
  s.fit.learning_rate = fit.at("learning_rate").get<float>();
  s.fit.chamfer_mask_weight = fit.at("chamfer_mask_weight").get<double>();
  s.fit.silhouette_weight = fit.at("silhouette_weight").get<double>();
  s.fit.smoothness_weight = fit.at("smoothness_weight").get<double>();
  s.fit.views_per_step = fit.at("views_per_step").get<int>();
  s.fit.seed = fit.at("seed").get<uint64_t>();
  options.manifest = report.at("manifest").get<std::string>();
  options.split = dataset::parse_split(report.at("split").get<std::string>());
  options.template_rings = report.at("template_rings").get<int>();
  s.template_mesh = make_template_sphere(options.template_rings);
  const Json& shard = report.at("shard");
  options.shape_metrics = shard.at("shape_metrics").get<bool>();
  options.sheet_items = shard.at("sheet_items").get<int>();
  options.threads = threads;
}

// An item's outcome as its shard's report lists it: the inverse of pseudogt_summary.cpp's
// item_figures, so that the joined report says what an unsharded one does.
ItemOutcome outcome_of(const Json& item) {
  ItemOutcome o;
  o.ok = item.at("status").get<std::string>() == "ok";
  if (!o.ok) {
    o.reason = item.at("reason").get<std::string>();
    return o;
  }
  o.fit_iou = item.at("fit_iou").get<double>();
  o.visible_fraction = item.at("visible_fraction").get<double>();
  o.resumed = item.at("resumed").get<bool>();
  const Json& seconds = item.at("seconds");
  o.fit_seconds = seconds.at("fit").get<double>();
  o.projection_seconds = seconds.at("projection").get<double>();
  o.total_seconds = seconds.at("total").get<double>();
  if (item.contains("visibility_agreement")) o.agreement = item.at("visibility_agreement");
  return o;
}

// Each input's outcome from its shard's record, and the per-asset records in the builder's
// order: first appearance among the rows it fits (not refused). A shard lists its own rows and
// assets in that order, so each is the next one of its shard's lists; an asset whose fit failed
// has a record without its name.
PseudoGtBuild joined_build(const std::vector<ShardRecord>& records,
                           const std::vector<PseudoGtInput>& inputs, ShapeFit shape_fit) {
  const std::vector<size_t> numbers = asset_numbers(inputs);
  const size_t count = records.size();
  std::vector<size_t> next_item(count, 0), next_asset(count, 0);
  std::vector<bool> seen(inputs.size(), false);  // per asset number (fewer than the inputs)
  PseudoGtBuild build;
  for (size_t i = 0; i < inputs.size(); ++i) {
    const size_t shard = numbers[i] % count;
    const ShardRecord& r = records[shard];
    const Json& items = r.json.at("items");
    if (next_item[shard] >= items.size() ||
        items.at(next_item[shard]).at("id").get<std::string>() != inputs[i].id) {
      throw file_error(r.report.string(),
                       "does not list item " + inputs[i].id + " (dataset row " +
                           std::to_string(inputs[i].row) + ") where shard " + r.shard.name() +
                           "'s rows put it: the dataset manifest changed since; run the shard "
                           "again");
    }
    build.outcomes.push_back(outcome_of(items.at(next_item[shard]++)));
    if (shape_fit != ShapeFit::per_asset || seen[numbers[i]] ||
        !refusal(inputs[i], shape_fit).empty()) {
      continue;
    }
    seen[numbers[i]] = true;
    const Json& record = r.json.at("assets").at(next_asset[shard]++);
    build.assets.push_back(
        AssetFit{inputs[i].asset, true, record.at("resumed").get<bool>(), record});
  }
  for (const ShardRecord& r : records) {
    const size_t shard = size_t(r.shard.index);
    if (next_item[shard] != r.json.at("items").size()) {
      throw file_error(r.report.string(),
                       "lists items that the dataset manifest no longer gives shard " +
                           r.shard.name() + ": run the shard again");
    }
    build.wall_seconds =
        std::max(build.wall_seconds, r.json.at("summary").at("wall_seconds").get<double>());
  }
  return build;
}

}  // namespace

JoinedSet join_pseudogt_shards(const fs::path& set, int threads) {
  std::vector<ShardRecord> records = find_records(set);
  check_complete(records, set);
  for (ShardRecord& r : records) r.json = read_report(r);
  check_same_options(records);
  PseudoGtSettings s;
  SummaryOptions options;
  std::vector<PseudoGtInput> inputs;
  PseudoGtBuild build;
  try {
    read_run(records.front().json, set, threads, s, options);
    inputs = read_pseudogt_inputs(
        records.front().json.at("shard").at("dataset_manifest").get<std::string>(), options.split);
    build = joined_build(records, inputs, s.shape_fit);
  } catch (const Json::exception& error) {
    throw Error("a shard record in " + (set / "shards").string() +
                " is not one of meshinv pseudogt: " + error.what());
  }
  JoinedSet joined;
  joined.summary = write_pseudogt_summary(s, inputs, build, options);
  joined.shards = int(records.size());
  joined.items = inputs.size();
  joined.wall_seconds = build.wall_seconds;
  return joined;
}

}  // namespace meshinv::pseudogt
