#include "core/dataset/dataset_manifest.h"

#include <fstream>

#include "geometry/atomic_output.h"
#include "geometry/csv.h"
#include "geometry/error.h"

namespace meshinv::dataset {

const std::vector<std::string>& dataset_manifest_header() {
  static const std::vector<std::string> header = {"id",   "split",  "asset",   "class",  "photo",
                                                  "mask", "camera", "gt_mesh", "status", "reason"};
  return header;
}

std::vector<DatasetRow> read_dataset_manifest(const std::string& path) {
  const CsvTable table = read_csv(path);
  std::vector<size_t> c;
  for (const std::string& name : dataset_manifest_header()) c.push_back(table.column(name, path));
  std::vector<DatasetRow> rows;
  for (size_t r = 0; r < table.rows.size(); ++r) {
    const std::vector<std::string>& f = table.rows[r];
    DatasetRow row;
    row.id = f[c[0]];
    row.split = f[c[1]];
    row.asset = f[c[2]];
    try {
      size_t used = 0;
      row.class_index = std::stoi(f[c[3]], &used);
      if (used != f[c[3]].size()) throw std::invalid_argument("trailing text");
    } catch (const std::exception&) {
      throw file_error(
          path, "row " + std::to_string(r + 1) + ": class '" + f[c[3]] + "' is not an integer");
    }
    row.photo = f[c[4]];
    row.mask = f[c[5]];
    row.camera = f[c[6]];
    row.gt_mesh = f[c[7]];
    row.status = f[c[8]];
    row.reason = f[c[9]];
    if (row.status != "ok" && row.status != "skipped") {
      throw file_error(path, "row " + std::to_string(r + 1) + ": status '" + row.status +
                                 "' is neither ok nor skipped");
    }
    rows.push_back(row);
  }
  return rows;
}

void write_dataset_manifest(const std::string& path, const std::vector<DatasetRow>& rows) {
  StagedOutput output;
  const std::string temporary = output.stage(path);
  {
    std::ofstream out(temporary, std::ios::binary);
    out << csv_line(dataset_manifest_header());
    for (const DatasetRow& r : rows) {
      out << csv_line({r.id, r.split, r.asset, std::to_string(r.class_index), r.photo, r.mask,
                       r.camera, r.gt_mesh, r.status, r.reason});
    }
    if (!out.flush()) throw file_error(path, "cannot write the manifest");
  }
  output.commit();
}

}  // namespace meshinv::dataset
