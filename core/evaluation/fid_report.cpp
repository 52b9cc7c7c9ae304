#include "core/evaluation/fid_report.h"

#include <filesystem>
#include <sstream>

#include "core/evaluation/fid_protocol.h"
#include "core/evaluation/item_features.h"
#include "core/reconstruction/file_hash.h"

namespace meshinv::evaluation {

namespace {

using Json = nlohmann::ordered_json;

constexpr char kFidSkippedNote[] =
    "FID skipped: no --inception weights given (convert torchvision's inception_v3 state dict "
    "with tools/convert_inception.py; docs/evaluation.md)";

}  // namespace

Json FidWeights::identity() const { return {{"weights_hash", hash}, {"input_size", input_size}}; }

Json FidWeights::json() const {
  return {{"path", path}, {"hash", hash}, {"input_size", input_size}};
}

FidWeights FidWeights::from_json(const Json& json) {
  return {json.at("path").get<std::string>(), json.at("hash").get<std::string>(),
          json.at("input_size").get<int>()};
}

Json fid_report(const FidWeights* fid, const std::vector<Json>& records,
                const std::string& items_folder) {
  if (!fid) return {{"computed", false}, {"note", kFidSkippedNote}};
  std::vector<Eigen::MatrixXf> features;
  int other_weights = 0;
  for (const Json& record : records) {
    const Json* inception = record.contains("inception") ? &record["inception"] : nullptr;
    if (!inception || inception->value("weights_hash", "") != fid->hash ||
        inception->value("input_size", 0) != fid->input_size) {
      ++other_weights;
      continue;
    }
    const std::string id = record.value("id", "");
    features.push_back(read_item_features(
        (std::filesystem::path(items_folder) / id / kItemFeaturesFile).string()));
  }
  Json report = {{"weights", fid->json()},
                 {"items", features.size()},
                 {"items_without_features", other_weights}};
  if (features.size() < 2) {
    report["computed"] = false;
    report["note"] = "FID skipped: " + std::to_string(features.size()) +
                     " item(s) with features of these weights and input size, at least 2 needed "
                     "(items done without --inception or with other weights have none)";
    return report;
  }
  const FidScores s = fid_scores(features);
  report["computed"] = true;
  report["fid_1"] = s.fid_1;
  report["fid_10"] = s.fid_10;
  report["fid_12"] = s.fid_12;
  report["fid_10_reference_filter"] = s.fid_10_reference_filter;
  report["note"] =
      "FID_1: predictions vs inputs (black background); FID_12: the reconstructions' 12 views vs "
      "the assets' 12 views (white background); FID_10: without 90° and 270°; "
      "fid_10_reference_filter: the reference's filter, which drops only 270° (11 views). " +
      std::to_string(features.size()) + " items: " + std::to_string(features.size()) +
      " samples per FID_1 set, 12 per item for FID_12; FID is biased upwards at so few "
      "samples, so compare runs over the same items only.";
  return report;
}

std::string fid_summary_line(const nlohmann::ordered_json& fid) {
  if (!fid.value("computed", false)) return fid.value("note", "FID skipped");
  std::ostringstream line;
  line << "FID_1 " << fid["fid_1"].get<double>() << ", FID_10 " << fid["fid_10"].get<double>()
       << ", FID_12 " << fid["fid_12"].get<double>() << " over " << fid["items"].get<int>()
       << " items";
  return line.str();
}

FidNetwork load_fid_network(const std::string& weights, int size) {
  return FidNetwork{weights, reconstruction::file_hash(weights), InceptionFeatures(weights, size)};
}

}  // namespace meshinv::evaluation
