#pragma once
// The summary of an evaluation run (`meshinv evaluate`, docs/evaluation.md): from the per-item
// records (each item's item.json), the mean and median of every metric over the items that have
// it, per-stage mean timings, the skipped rows with their reasons, as report.json and report.md.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace meshinv::evaluation {

struct SkippedItem {
  std::string id, reason;
};

// A summarised number: its name in the report, its JSON pointer inside an item record, and
// whether a lower value is the better one (the Chamfer distance and the input view's mean-colour
// error; every other metric is a score).
struct SummaryEntry {
  std::string name, pointer;
  bool lower_is_better = false;
};

// The metrics the summary lists, in order (mask IoUs, Chamfer, F-scores, voxel IoU, novel views,
// the input view's fidelity).
const std::vector<SummaryEntry>& summary_entries();

// The entry's name in a report over items like `item`: an F-score is named by the threshold the
// item used ("fscore@0.02"), the F-score thresholds being options.
std::string summary_name(const SummaryEntry& entry, const nlohmann::ordered_json& item);

// The entry's value in an item record; nothing when the item lacks it (or it is not a number).
std::optional<double> summary_value(const SummaryEntry& entry, const nlohmann::ordered_json& item);

// {"count", "mean", "median"} of `values` ({"count": 0} for none).
nlohmann::ordered_json summary_statistics(std::vector<double> values);

// `items`: the records of the evaluated items (id, asset, metrics, seconds). `header`: run-level
// fields written first (model, options, FID note, …).
nlohmann::ordered_json evaluation_report_json(const nlohmann::ordered_json& header,
                                              const std::vector<nlohmann::ordered_json>& items,
                                              const std::vector<SkippedItem>& skipped);

// report.md of a report_json() value: the summary table, per-item table, timings, skipped rows.
std::string evaluation_report_markdown(const nlohmann::ordered_json& report);

}  // namespace meshinv::evaluation
