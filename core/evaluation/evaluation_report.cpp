#include "core/evaluation/evaluation_report.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace meshinv::evaluation {
namespace {

using Json = nlohmann::ordered_json;

const Json* find(const Json& record, const std::string& pointer) {
  const Json::json_pointer p(pointer);
  if (!record.contains(p)) return nullptr;
  const Json& value = record.at(p);
  return value.is_number() ? &value : nullptr;
}

std::string number(const Json& value) {
  if (!value.is_number()) return "–";
  std::ostringstream out;
  out << std::setprecision(4) << value.get<double>();
  return out.str();
}

}  // namespace

Json summary_statistics(std::vector<double> values) {
  if (values.empty()) return {{"count", 0}};
  std::sort(values.begin(), values.end());
  double sum = 0;
  for (const double v : values) sum += v;
  const size_t n = values.size();
  const double median = n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  return {{"count", n}, {"mean", sum / double(n)}, {"median", median}};
}

std::string summary_name(const SummaryEntry& entry, const Json& item) {
  if (entry.pointer.rfind("/metrics/fscores/", 0) == 0) {
    const std::string threshold_pointer =
        entry.pointer.substr(0, entry.pointer.size() - 6) + "threshold";
    if (const Json* t = find(item, threshold_pointer)) return "fscore@" + number(*t);
  }
  return entry.name;
}

std::optional<double> summary_value(const SummaryEntry& entry, const Json& item) {
  if (const Json* v = find(item, entry.pointer)) return v->get<double>();
  return std::nullopt;
}

const std::vector<SummaryEntry>& summary_entries() {
  static const std::vector<SummaryEntry> entries = {
      {"mask_iou_input", "/metrics/mask_iou_input"},
      {"mask_iou_ground_truth", "/metrics/mask_iou_ground_truth"},
      {"chamfer_l2", "/metrics/chamfer_l2", true},
      {"fscore@0.01", "/metrics/fscores/0/fscore"},
      {"fscore@0.02", "/metrics/fscores/1/fscore"},
      {"fscore@0.05", "/metrics/fscores/2/fscore"},
      {"voxel_iou", "/metrics/voxel_iou/iou"},
      {"voxel_iou_exact", "/metrics/voxel_iou/iou_exact"},
      {"novel_view_psnr", "/metrics/novel_views/psnr"},
      {"novel_view_ssim", "/metrics/novel_views/ssim"},
      {"novel_view_mask_iou", "/metrics/novel_views/mask_iou"},
      {"input_view_psnr", "/metrics/input_view/psnr"},
      {"input_view_ssim", "/metrics/input_view/ssim"},
      {"input_view_colour_error", "/metrics/input_view/mean_colour_error", true},
  };
  return entries;
}

Json evaluation_report_json(const Json& header, const std::vector<Json>& items,
                            const std::vector<SkippedItem>& skipped) {
  Json report = header;
  Json summary = Json::object();
  for (const SummaryEntry& entry : summary_entries()) {
    std::vector<double> values;
    for (const Json& item : items) {
      if (const auto v = summary_value(entry, item)) values.push_back(*v);
    }
    if (!values.empty()) {
      summary[summary_name(entry, items.front())] = summary_statistics(values);
    }
  }
  report["summary"] = summary;
  Json timings = Json::object();
  if (!items.empty() && items.front().contains("seconds")) {
    for (const auto& [stage, unused] : items.front()["seconds"].items()) {
      std::vector<double> values;
      for (const Json& item : items) {
        if (const Json* v = find(item, "/seconds/" + stage)) values.push_back(v->get<double>());
      }
      timings[stage] = summary_statistics(values);
    }
  }
  report["seconds_per_item"] = timings;
  report["evaluated"] = items.size();
  Json skipped_json = Json::array();
  for (const SkippedItem& s : skipped) skipped_json.push_back({{"id", s.id}, {"reason", s.reason}});
  report["skipped"] = skipped_json;
  report["items"] = items;
  return report;
}

namespace {

// The FID line(s): the scores with their note, or the reason there are none (a plain string
// in reports from before the Inception network).
std::string fid_markdown(const Json& fid) {
  std::ostringstream md;
  if (fid.is_string()) {
    md << "- FID: " << fid.get<std::string>() << "\n";
  } else if (!fid.value("computed", false)) {
    md << "- FID: " << fid.value("note", "skipped") << "\n";
  } else {
    md << "- FID (Inception weights `" << fid["/weights/path"_json_pointer].get<std::string>()
       << "`, " << fid.value("items", 0) << " items): FID_1 " << number(fid["fid_1"]) << ", FID_10 "
       << number(fid["fid_10"]) << ", FID_12 " << number(fid["fid_12"])
       << ", FID_10 with the reference's filter (11 views) "
       << number(fid["fid_10_reference_filter"]) << ". " << fid.value("note", "") << "\n";
  }
  return md.str();
}

}  // namespace

std::string evaluation_report_markdown(const Json& report) {
  std::ostringstream md;
  const std::string method = report.value("method", "gan_inversion");
  md << "# Evaluation report: "
     << (method == "no_prior"        ? "no-prior baseline"
         : method == "gan_inversion" ? "GAN inversion"
                                     : method)
     << "\n\n- method: `" << method << "`\n";
  if (report.contains("manifest"))
    md << "- manifest: `" << report["manifest"].get<std::string>() << "`\n";
  if (report.contains("model") && report["model"].is_object())
    md << "- model: `" << report["/model/path"_json_pointer].get<std::string>() << "`\n";
  md << "- items evaluated: " << report.value("evaluated", 0)
     << ", skipped: " << report["skipped"].size() << "\n";
  if (report.contains("fid")) md << fid_markdown(report["fid"]);
  md << "\n## Summary\n\n| metric | mean | median | items |\n|---|---|---|---|\n";
  for (const auto& [name, s] : report["summary"].items()) {
    md << "| " << name << " | " << number(s.value("mean", Json())) << " | "
       << number(s.value("median", Json())) << " | " << s.value("count", 0) << " |\n";
  }
  md << "\n## Items\n\n| id | asset | mask IoU (input) | mask IoU (GT) | Chamfer-L2 | F@τ₂ | "
        "3D IoU | PSNR | SSIM | view IoU | input PSNR | input colour error |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Json& item : report["items"]) {
    auto at = [&](const std::string& pointer) {
      const Json* v = find(item, pointer);
      return v ? number(*v) : std::string("–");
    };
    md << "| " << item.value("id", "") << " | " << item.value("asset", "") << " | "
       << at("/metrics/mask_iou_input") << " | " << at("/metrics/mask_iou_ground_truth") << " | "
       << at("/metrics/chamfer_l2") << " | " << at("/metrics/fscores/1/fscore") << " | "
       << at("/metrics/voxel_iou/iou")
       << (item.contains("/metrics/voxel_iou/approximate"_json_pointer) &&
                   item["/metrics/voxel_iou/approximate"_json_pointer] == true
               ? "*"
               : "")
       << " | " << at("/metrics/novel_views/psnr") << " | " << at("/metrics/novel_views/ssim")
       << " | " << at("/metrics/novel_views/mask_iou") << " | " << at("/metrics/input_view/psnr")
       << " | " << at("/metrics/input_view/mean_colour_error") << " |\n";
  }
  md << "\nF@τ₂: the F-score at the second threshold. PSNR, SSIM, view IoU: the novel views; "
        "input: the input view inside both masks. 3D IoU *: approximate, a surface was not "
        "closed and its inside is a 3-axis ray-parity vote (the item's `metrics.voxel_iou.note` "
        "says which and why; `voxel_iou_exact` summarises the exact ones only); “–”: not "
        "computed.\n";
  md << "\n## Seconds per item\n\n| stage | mean | median |\n|---|---|---|\n";
  for (const auto& [stage, s] : report["seconds_per_item"].items()) {
    md << "| " << stage << " | " << number(s.value("mean", Json())) << " | "
       << number(s.value("median", Json())) << " |\n";
  }
  if (!report["skipped"].empty()) {
    md << "\n## Skipped rows\n\n| id | reason |\n|---|---|\n";
    for (const Json& s : report["skipped"]) {
      std::string reason = s.value("reason", "");
      std::replace(reason.begin(), reason.end(), '|', '/');
      md << "| " << s.value("id", "") << " | " << reason << " |\n";
    }
  }
  return md.str();
}

}  // namespace meshinv::evaluation
