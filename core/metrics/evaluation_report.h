#pragma once
// The summary of an evaluation run (`meshinv evaluate`, docs/evaluation.md): from the per-item
// records (each item's item.json), the mean and median of every metric over the items that have
// it, per-stage mean timings, the skipped rows with their reasons, as report.json and report.md.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace meshinv::metrics {

struct SkippedItem {
  std::string id, reason;
};

// A summarised number: its name in the report and its JSON pointer inside an item record.
struct SummaryEntry {
  std::string name, pointer;
};

// The metrics the summary lists, in order (mask IoUs, Chamfer, F-scores, voxel IoU, novel views).
const std::vector<SummaryEntry>& summary_entries();

// `items`: the records of the evaluated items (id, asset, metrics, seconds). `header`: run-level
// fields written first (model, options, FID note, …).
nlohmann::ordered_json evaluation_report_json(const nlohmann::ordered_json& header,
                                              const std::vector<nlohmann::ordered_json>& items,
                                              const std::vector<SkippedItem>& skipped);

// report.md of a report_json() value: the summary table, per-item table, timings, skipped rows.
std::string evaluation_report_markdown(const nlohmann::ordered_json& report);

}  // namespace meshinv::metrics
