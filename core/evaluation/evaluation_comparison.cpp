#include "core/evaluation/evaluation_comparison.h"

#include <filesystem>
#include <iomanip>
#include <map>
#include <sstream>
#include <vector>

#include "core/evaluation/evaluation_report.h"
#include "core/evaluation/item_record.h"
#include "geometry/error.h"

namespace meshinv::evaluation {
namespace {

using Json = nlohmann::ordered_json;

std::string number(const Json& statistics, const char* key) {
  if (!statistics.contains(key)) return "–";
  std::ostringstream out;
  out << std::setprecision(4) << statistics[key].get<double>();
  return out.str();
}

std::map<std::string, const Json*> items_by_id(const Json& report) {
  std::map<std::string, const Json*> items;
  if (report.contains("items")) {
    for (const Json& item : report["items"]) items[item.value("id", "")] = &item;
  }
  return items;
}

std::string describe(const LabelledReport& r) {
  std::string text =
      "`" + r.label + "`: method `" + r.report.value("method", "gan_inversion") + "`";
  if (r.report.contains("model") && r.report["model"].is_object()) {
    text += ", model `" + r.report["model"].value("path", "") + "`";
  }
  return text;
}

}  // namespace

std::string evaluation_comparison_markdown(const LabelledReport& first,
                                           const LabelledReport& second) {
  const auto first_items = items_by_id(first.report);
  const auto second_items = items_by_id(second.report);
  std::vector<std::pair<const Json*, const Json*>> common;  // in the first's id order
  for (const auto& [id, item] : first_items) {
    const auto other = second_items.find(id);
    if (other != second_items.end()) common.emplace_back(item, other->second);
  }
  if (common.empty()) {
    throw Error("the evaluations " + first.label + " and " + second.label +
                " have no item in common");
  }
  for (const SummaryEntry& entry : summary_entries()) {
    const std::string a = summary_name(entry, *common.front().first);
    const std::string b = summary_name(entry, *common.front().second);
    if (a != b) {
      throw Error("the evaluations " + first.label + " and " + second.label +
                  " used different F-score thresholds (" + a + " vs " + b + ")");
    }
  }

  std::ostringstream md;
  md << "# " << first.label << " vs " << second.label << "\n\n"
     << "- A: " << describe(first) << "\n- B: " << describe(second) << "\n"
     << "- items in common: " << common.size() << " (A has " << first_items.size() << ", B has "
     << second_items.size() << ")\n\n"
     << "| metric | A mean | B mean | A median | B median | items | A better | B better |\n"
     << "|---|---|---|---|---|---|---|---|\n";
  for (const SummaryEntry& entry : summary_entries()) {
    std::vector<double> a_values, b_values;
    int a_better = 0, b_better = 0;
    for (const auto& [a_item, b_item] : common) {
      const auto a = summary_value(entry, *a_item);
      const auto b = summary_value(entry, *b_item);
      if (!a || !b) continue;  // a metric only compares on the items where both computed it
      a_values.push_back(*a);
      b_values.push_back(*b);
      if (*a != *b) ((*a < *b) == entry.lower_is_better ? a_better : b_better) += 1;
    }
    if (a_values.empty()) continue;
    const Json a = summary_statistics(a_values), b = summary_statistics(b_values);
    md << "| " << summary_name(entry, *common.front().first) << (entry.lower_is_better ? " ↓" : "")
       << " | " << number(a, "mean") << " | " << number(b, "mean") << " | " << number(a, "median")
       << " | " << number(b, "median") << " | " << a_values.size() << " | " << a_better << " | "
       << b_better << " |\n";
  }
  md << "\nMeans and medians over the items both evaluations have and computed the metric for; "
        "“A better” / “B better”: on how many of those items (ties count for neither). "
        "Higher is better except for ↓.\n";
  return md.str();
}

LabelledReport LabelledReport::of_folder(const std::string& folder) {
  const std::filesystem::path path = std::filesystem::path(folder) / "report.json";
  if (!std::filesystem::exists(path)) {
    throw file_error(path.string(), "does not exist (not an evaluation?)");
  }
  return {folder, read_json_object(path.string())};
}

}  // namespace meshinv::evaluation
