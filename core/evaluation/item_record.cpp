#include "core/evaluation/item_record.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <vector>

#include "core/inversion/inverter.h"
#include "geometry/error.h"

namespace meshinv::evaluation {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

Json read_json_object(const std::string& path) {
  std::ifstream in(path);
  Json record = Json::parse(in, nullptr, false);
  if (record.is_discarded() || !record.is_object()) throw file_error(path, "is not valid JSON");
  return record;
}

std::string record_method(const Json& record) {
  return record.value("method",
                      inversion::inversion_method_name(inversion::InversionMethod::gan_inversion));
}

void check_one_method(const std::string& items_folder, const std::string& method) {
  if (!fs::is_directory(items_folder)) return;
  std::vector<fs::path> records;
  for (const fs::directory_entry& entry : fs::directory_iterator(items_folder)) {
    if (fs::exists(entry.path() / kItemRecordFile))
      records.push_back(entry.path() / kItemRecordFile);
  }
  std::sort(records.begin(), records.end());
  for (const fs::path& path : records) {
    const std::string found = record_method(read_json_object(path.string()));
    if (found != method) {
      throw file_error(path.string(), "was written by method " + found + ", this run is " + method +
                                          ": one output folder holds one method's "
                                          "items (give another -o)");
    }
  }
}

}  // namespace meshinv::evaluation
