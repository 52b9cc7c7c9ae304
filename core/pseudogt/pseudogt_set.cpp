#include "core/pseudogt/pseudogt_set.h"

#include <cstdio>
#include <fstream>

#include "core/scaleout/shard.h"
#include "geometry/csv.h"
#include "geometry/error.h"

namespace meshinv::pseudogt {
namespace {

std::string format_number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", x);
  return text;
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ",") + name;
  return text;
}

// The fields of one manifest row, checked; errors name the file, the line and the column.
struct RowReader {
  const std::string& path;
  int line;

  Error error(const std::string& problem) const {
    return file_error(path, "line " + std::to_string(line) + ": " + problem);
  }
  const std::string& path_field(const std::string& value, const std::string& column) const {
    if (value.empty()) throw error("empty " + column + " path");
    return value;
  }
  double number(const std::string& value, const std::string& column) const {
    size_t used = 0;
    double x = 0;
    try {
      x = std::stod(value, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != value.size()) {
      throw error(column + " \"" + value + "\" is not a number");
    }
    return x;
  }
  int64_t class_index(const std::string& value) const {
    size_t used = 0;
    long long index = -1;
    try {
      index = std::stoll(value, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != value.size() || index < 0) {
      throw error("class \"" + value + "\" is not a non-negative integer");
    }
    return index;
  }
};

}  // namespace

const std::vector<std::string>& pseudogt_manifest_header() {
  static const std::vector<std::string> header = {
      "id",    "asset", "class",   "texture",          "mesh_map", "camera",
      "photo", "mask",  "fit_iou", "visible_fraction", "status",   "reason"};
  return header;
}

std::string item_file(const std::string& id, const std::string& name) {
  return "items/" + id + "/" + name;
}

std::string shard_record_folder(int index, int count) {
  return "shards/" + scaleout::Shard{index, count}.record_name();
}

PseudoGtRow finished_row(const std::string& id, const std::string& asset, int64_t class_index,
                         double fit_iou, double visible_fraction) {
  PseudoGtRow row;
  row.id = id;
  row.asset = asset;
  row.class_index = class_index;
  row.texture = item_file(id, "texture.png");
  row.mesh_map = item_file(id, "mesh_map.npy");
  row.camera = item_file(id, "camera.json");
  row.photo = item_file(id, "photo.png");
  row.mask = item_file(id, "mask.png");
  row.fit_iou = fit_iou;
  row.visible_fraction = visible_fraction;
  return row;
}

PseudoGtRow skipped_row(const std::string& id, const std::string& asset, int64_t class_index,
                        const std::string& reason) {
  PseudoGtRow row;
  row.id = id;
  row.asset = asset;
  row.class_index = class_index;
  row.ok = false;
  row.reason = reason;
  return row;
}

void write_pseudogt_manifest(const std::string& file, const std::string& path,
                             const std::vector<PseudoGtRow>& rows) {
  std::ofstream out(file);
  out << csv_line(pseudogt_manifest_header());
  for (const PseudoGtRow& r : rows) {
    const std::string class_text = std::to_string(r.class_index);
    if (r.ok) {
      out << csv_line({r.id, r.asset, class_text, r.texture, r.mesh_map, r.camera, r.photo, r.mask,
                       format_number(r.fit_iou), format_number(r.visible_fraction), "ok", ""});
    } else {
      out << csv_line({r.id, r.asset, class_text, "", "", "", "", "", "", "", "skipped", r.reason});
    }
  }
  if (!out) throw file_error(path, "cannot write");
}

std::vector<PseudoGtRow> read_pseudogt_manifest(const std::string& path) {
  const CsvTable table = read_csv(path);
  const std::string expected = joined(pseudogt_manifest_header());
  if (joined(table.header) != expected) {
    throw file_error(path,
                     "header must be \"" + expected + "\", got \"" + joined(table.header) + "\"");
  }
  std::vector<PseudoGtRow> rows;
  for (size_t r = 0; r < table.rows.size(); ++r) {
    const std::vector<std::string>& f = table.rows[r];
    const RowReader reader{path, int(r) + 2};
    PseudoGtRow row;
    row.line = reader.line;
    row.id = f[0];
    row.asset = f[1];
    row.class_index = reader.class_index(f[2]);
    if (f[10] == "skipped") {
      row.ok = false;
      row.reason = f[11];
      rows.push_back(row);
      continue;
    }
    if (f[10] != "ok") throw reader.error("status must be ok or skipped, got \"" + f[10] + "\"");
    row.texture = reader.path_field(f[3], "texture");
    row.mesh_map = reader.path_field(f[4], "mesh_map");
    row.camera = reader.path_field(f[5], "camera");
    row.photo = reader.path_field(f[6], "photo");
    row.mask = reader.path_field(f[7], "mask");
    row.fit_iou = reader.number(f[8], "fit_iou");
    row.visible_fraction = reader.number(f[9], "visible_fraction");
    rows.push_back(row);
  }
  return rows;
}

}  // namespace meshinv::pseudogt
