#include "geometry/assets/asset_table.h"

#include <algorithm>
#include <set>

#include "geometry/assets/canonical_frame.h"
#include "geometry/csv.h"
#include "geometry/error.h"

namespace meshinv {

std::vector<AssetEntry> read_asset_table(const std::string& path) {
  const CsvTable table = read_csv(path);
  const size_t id = table.column("id", path), source = table.column("source", path),
               axes = table.column("axes", path), texture = table.column("texture", path),
               split = table.column("split", path), note = table.column("note", path);
  std::vector<AssetEntry> entries;
  std::set<std::string> ids;
  for (size_t r = 0; r < table.rows.size(); ++r) {
    const std::vector<std::string>& row = table.rows[r];
    const std::string where = "row " + std::to_string(r + 1) + " ('" + row[id] + "')";
    AssetEntry e;
    e.id = row[id];
    e.source = row[source];
    e.axes = row[axes];
    e.texture = row[texture];
    e.split = row[split];
    e.note = row[note];
    const bool id_ok = !e.id.empty() && std::all_of(e.id.begin(), e.id.end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
    }) && e.id[0] != '.';
    if (!id_ok) throw file_error(path, where + ": id must be letters, digits, '-', '_', '.'");
    if (!ids.insert(e.id).second) throw file_error(path, where + ": id repeats");
    if (e.source.empty()) throw file_error(path, where + ": no source file");
    if (e.split != "train" && e.split != "val") {
      throw file_error(path, where + ": split must be train or val, not '" + e.split + "'");
    }
    try {
      e.rotation = parse_axis_mapping(e.axes);
    } catch (const Error& error) {
      throw file_error(path, where + ": " + error.what());
    }
    entries.push_back(e);
  }
  if (entries.empty()) throw file_error(path, "lists no assets");
  return entries;
}

}  // namespace meshinv
