#pragma once
// An evaluated item's record, items/<id>/item.json (docs/evaluation.md): the item's metrics,
// timings and the method that produced it. Its presence marks the item done: a resumed run skips
// it and the report reads it.
#include <nlohmann/json.hpp>
#include <string>

namespace meshinv::evaluation {

inline constexpr char kItemRecordFile[] = "item.json";

// An item.json (or a report.json). Throws meshinv::Error naming `path` unless it holds a JSON
// object.
nlohmann::ordered_json read_json_object(const std::string& path);

// The method a record was written by (inversion_method_name; items from before the no-prior
// variant were all the GAN inversion's).
std::string record_method(const nlohmann::ordered_json& record);

// One output folder holds one method's items: resuming with the other method would mix the two
// in one report. Throws meshinv::Error naming the first (in path order) item.json under
// `items_folder` written by another method than `method`. Nothing to check for a missing folder.
void check_one_method(const std::string& items_folder, const std::string& method);

}  // namespace meshinv::evaluation
