#include "core/reconstruction/batch_report.h"

#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

#include "core/reconstruction/reconstruction_files.h"
#include "geometry/atomic_output.h"
#include "geometry/error.h"

namespace meshinv::reconstruction {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

constexpr char kReportName[] = "batch_report";

// A key of `json`, or null when absent (older reports have no mask_source or input_view).
Json value_or_null(const Json& json, const char* key) {
  const auto found = json.find(key);
  return found == json.end() ? Json() : *found;
}

// The figures of a finished item from its report.json.
void add_item_figures(const fs::path& report_path, Json& item) {
  std::ifstream in(report_path);
  const Json report = Json::parse(in, nullptr, false);
  if (report.is_discarded() || !report.is_object()) {
    throw file_error(report_path.string(), "is not valid JSON");
  }
  item["mask_source"] = value_or_null(report, "mask_source");
  item["mask_iou"] = value_or_null(report, "mask_iou");
  Json view = value_or_null(report, "input_view");
  if (view.is_object()) {
    view = {{"pixels", value_or_null(view, "pixels")},
            {"psnr", value_or_null(view, "psnr")},
            {"ssim", value_or_null(view, "ssim")},
            {"mean_colour_error", value_or_null(view, "mean_colour_error")}};
  }
  item["input_view"] = view;
  const Json timings = value_or_null(report, "timings_seconds");
  item["seconds"] = timings.is_object() ? value_or_null(timings, "total") : Json();
}

// The item of row `k`: done (its folder holds a finished reconstruction), failed (`failures`
// names it) or pending.
Json item_json(size_t k, const BatchRow& row, const fs::path& output,
               const std::map<size_t, std::string>& failures) {
  Json item = {{"index", k},
               {"row", row.row},
               {"photo", row.photo.empty() ? Json() : Json(row.photo)},
               {"output",
                row.output.empty() ? Json() : Json(row.output.lexically_relative(output).string())},
               {"status", "pending"},
               {"reason", nullptr},
               {"mask_source", nullptr},
               {"mask_iou", nullptr},
               {"input_view", nullptr},
               {"seconds", nullptr}};
  const auto failure = failures.find(k);
  if (!row.output.empty() && holds_finished_output(row.output, reconstruction_folder_contents())) {
    item["status"] = "done";
    add_item_figures(row.output / "report.json", item);
  } else if (failure != failures.end()) {
    item["status"] = "failed";
    item["reason"] = failure->second;
  }
  return item;
}

Json shards_json(const std::vector<ShardRecord>& records, int shard_count) {
  std::vector<int> reported;
  Json names = Json::array(), missing = Json::array(), runs = Json::array();
  for (const ShardRecord& record : records) {
    reported.push_back(record.shard.index);
    names.push_back(record.shard.name());
    runs.push_back({{"shard", record.shard.name()},
                    {"host", record.host},
                    {"done", record.counts.done},
                    {"skipped", record.counts.skipped},
                    {"failed", record.counts.failed},
                    {"wall_seconds", record.wall_seconds}});
  }
  for (const scaleout::Shard& shard : scaleout::missing_shards(shard_count, reported)) {
    missing.push_back(shard.name());
  }
  return {{"count", shard_count}, {"reported", names}, {"missing", missing}, {"runs", runs}};
}

Json summary_json(const Json& items) {
  int done = 0, failed = 0, pending = 0, with_iou = 0;
  double iou_sum = 0, seconds = 0;
  for (const Json& item : items) {
    const std::string status = item["status"];
    if (status == "done") {
      ++done;
      if (item["mask_iou"].is_number()) {
        iou_sum += item["mask_iou"].get<double>();
        ++with_iou;
      }
      if (item["seconds"].is_number()) seconds += item["seconds"].get<double>();
    }
    failed += status == "failed";
    pending += status == "pending";
  }
  return {{"items", items.size()},
          {"done", done},
          {"failed", failed},
          {"pending", pending},
          {"mean_mask_iou", with_iou > 0 ? Json(iou_sum / with_iou) : Json()},
          {"item_seconds", seconds}};
}

// A number of the report with `digits` decimals, "–" for none.
std::string figure(const Json& value, int digits) {
  if (!value.is_number()) return "–";
  std::ostringstream text;
  text << std::fixed << std::setprecision(digits) << value.get<double>();
  return text.str();
}

// Markdown table cell text: a '|' would end the cell.
std::string cell(std::string text) {
  for (size_t at = text.find('|'); at != std::string::npos; at = text.find('|', at + 2)) {
    text.replace(at, 1, "\\|");
  }
  return text;
}

}  // namespace

Json batch_report_json(const std::string& list, const std::vector<BatchRow>& rows,
                       const fs::path& output, const std::vector<ShardRecord>& records,
                       int shard_count) {
  std::map<size_t, std::string> failures;
  for (const ShardRecord& record : records) {
    for (const BatchFailure& failure : record.counts.failures) {
      failures[failure.item] = failure.reason;
    }
  }
  Json items = Json::array();
  for (size_t k = 0; k < rows.size(); ++k) items.push_back(item_json(k, rows[k], output, failures));
  return {{"list", list},
          {"summary", summary_json(items)},
          {"shards", shards_json(records, shard_count)},
          {"items", items}};
}

std::string batch_report_markdown(const Json& report) {
  const Json& summary = report["summary"];
  const Json& shards = report["shards"];
  std::ostringstream md;
  md << "# Batch report: " << report["list"].get<std::string>() << "\n\n"
     << summary["items"] << " items: " << summary["done"] << " done, " << summary["failed"]
     << " failed, " << summary["pending"] << " pending; mean mask IoU "
     << figure(summary["mean_mask_iou"], 3) << " over the done items, "
     << figure(summary["item_seconds"], 1) << " s of reconstruction; shards reported "
     << shards["reported"].size() << " of " << shards["count"];
  if (!shards["missing"].empty()) md << " (missing " << shards["missing"].dump() << ")";
  md << "\n\n| item | row | photo | status | mask | mask IoU | PSNR | SSIM | seconds |\n"
     << "|---:|---:|---|---|---|---:|---:|---:|---:|\n";
  for (const Json& item : report["items"]) {
    std::string status = item["status"];
    if (item["reason"].is_string()) status += ": " + item["reason"].get<std::string>();
    const Json& view = item["input_view"];
    const auto view_figure = [&](const char* key, int digits) {
      return figure(view.is_object() ? value_or_null(view, key) : Json(), digits);
    };
    md << "| " << item["index"] << " | " << item["row"] << " | "
       << cell(item["photo"].is_string() ? item["photo"].get<std::string>() : "") << " | "
       << cell(status) << " | "
       << (item["mask_source"].is_string() ? item["mask_source"].get<std::string>() : "") << " | "
       << figure(item["mask_iou"], 3) << " | " << view_figure("psnr", 2) << " | "
       << view_figure("ssim", 3) << " | " << figure(item["seconds"], 1) << " |\n";
  }
  return md.str();
}

fs::path write_batch_report(const fs::path& output, const Json& report) {
  fs::create_directories(output);
  StagedOutput files;
  fs::path json_path = output / (std::string(kReportName) + ".json");
  const fs::path md_path = output / (std::string(kReportName) + ".md");
  {
    std::ofstream json(files.stage(json_path.string()));
    json << report.dump(2) << "\n";
    std::ofstream md(files.stage(md_path.string()));
    md << batch_report_markdown(report);
    if (!json || !md) throw file_error(output.string(), "cannot write the batch report");
  }
  files.commit();
  return json_path;
}

}  // namespace meshinv::reconstruction
