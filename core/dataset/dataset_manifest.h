#pragma once
// The dataset manifest (`meshinv dataset render` writes it, `meshinv pseudogt` reads it):
// DIR/manifest.csv with the header
//   id,split,asset,class,photo,mask,camera,gt_mesh,status,reason
// paths relative to DIR; split train|val; class an integer (0 for a one-category set); status
// ok|skipped with a short reason for skipped rows (CSV-quoted where needed).
#include <string>
#include <vector>

namespace meshinv::dataset {

struct DatasetRow {
  std::string id, split, asset;
  int class_index = 0;
  std::string photo, mask, camera, gt_mesh;
  std::string status = "ok", reason;
};

const std::vector<std::string>& dataset_manifest_header();

// Throws meshinv::Error naming `path` for a missing file or column, or a row whose class is not
// an integer or whose status is neither ok nor skipped.
std::vector<DatasetRow> read_dataset_manifest(const std::string& path);

// Writes all rows atomically (temporary file, then rename).
void write_dataset_manifest(const std::string& path, const std::vector<DatasetRow>& rows);

}  // namespace meshinv::dataset
