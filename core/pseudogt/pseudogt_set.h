#pragma once
// The pseudo-ground-truth set (docs/pseudogt.md): `meshinv pseudogt` writes it
// (core/pseudogt/pseudogt_builder.h), training reads it (core/train/pseudogt_dataset.h). In SET/:
//   manifest.csv  header id,asset,class,texture,mesh_map,camera,photo,mask,fit_iou,
//                 visible_fraction,status,reason; paths relative to SET; a `skipped` row has
//                 only its id, asset, class and reason
//   items/<id>/   texture.png (RGBA in the generator's full UV layout: RGB the photo's colour,
//                 A 255 visible / 0 not), mesh_map.npy (mesh_map_file.h), camera.json (the
//                 7-vector camera), photo.png, mask.png, preview.png and item.json (written
//                 last: it marks the item finished)
//   assets/<asset>.json  a per-asset fit's record
//   report.json, contact_sheet.png, shapes.png (with --shape-metrics)
//   shards/<i>-of-<N>/  a shard's record (`--shard i/N`): its rows' manifest.csv and report.json
//                 (report.json written last), which `meshinv pseudogt join` makes the set's from
#include <cstdint>
#include <string>
#include <vector>

namespace meshinv::pseudogt {

// The manifest's columns, in order.
const std::vector<std::string>& pseudogt_manifest_header();

// One manifest row.
struct PseudoGtRow {
  std::string id, asset;
  int64_t class_index = 0;
  std::string texture, mesh_map, camera, photo, mask;  // relative to the set's folder
  double fit_iou = 0, visible_fraction = 0;
  bool ok = true;      // status ok, else skipped
  std::string reason;  // why a row is skipped
  int line = 0;        // read rows: the row's line in the file when no field spans lines
};

// The files of an item, relative to the set's folder: items/<id>/<name>.
std::string item_file(const std::string& id, const std::string& name);

// A shard's record folder, relative to the set's folder: shards/<i>-of-<N>.
std::string shard_record_folder(int index, int count);

// The row of a finished item, its files where the layout puts them.
PseudoGtRow finished_row(const std::string& id, const std::string& asset, int64_t class_index,
                         double fit_iou, double visible_fraction);
// The row of an item that was not made, and why.
PseudoGtRow skipped_row(const std::string& id, const std::string& asset, int64_t class_index,
                        const std::string& reason);

// Writes the manifest into `file` (the file to write: `path` itself or its staged stand-in);
// errors name `path`.
void write_pseudogt_manifest(const std::string& file, const std::string& path,
                             const std::vector<PseudoGtRow>& rows);

// Every row of the manifest at `path`. Throws meshinv::Error naming `path` and the line for
// another header, a status other than ok or skipped, a class that is not a non-negative integer
// and, in an ok row, an empty path or a figure that is not a number.
std::vector<PseudoGtRow> read_pseudogt_manifest(const std::string& path);

}  // namespace meshinv::pseudogt
