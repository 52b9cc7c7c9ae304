#include "core/train/fitted_template.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "geometry/error.h"

namespace meshinv::train {
namespace {

std::string report_path(const std::string& pseudogt) {
  return (std::filesystem::path(pseudogt) / "report.json").string();
}

}  // namespace

std::optional<int> pseudogt_template_rings(const std::string& pseudogt) {
  using Json = nlohmann::ordered_json;
  const std::string path = report_path(pseudogt);
  if (!std::filesystem::exists(path)) return std::nullopt;
  std::ifstream in(path);
  Json report;
  try {
    in >> report;
  } catch (const Json::exception&) {
    throw file_error(path, "is not valid JSON");
  }
  if (!report.contains("template_rings")) return std::nullopt;
  if (!report["template_rings"].is_number_integer())
    throw file_error(path, "template_rings is not an integer");
  return report["template_rings"].get<int>();
}

void check_template_rings(const std::string& pseudogt, std::optional<int> fitted, int rings) {
  if (fitted && *fitted != rings) {
    throw file_error(report_path(pseudogt), "the pseudo-GT meshes were fitted on the " +
                                                std::to_string(*fitted) +
                                                "-ring template; --rings " + std::to_string(rings) +
                                                " would train on another");
  }
}

}  // namespace meshinv::train
