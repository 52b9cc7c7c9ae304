#pragma once
// One dataset row evaluated (docs/evaluation.md): its reconstruction (the reconstruction job of
// core/reconstruction, with the dataset camera in the photo's frame unless estimated), every
// metric against the row's ground truth, the novel-view and grid pictures, optionally the
// Inception features, and the item's record, items/<id>/item.json.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/dataset/dataset_manifest.h"
#include "core/evaluation/fid_report.h"
#include "core/evaluation/reconstruction_metrics.h"
#include "core/reconstruction/reconstruction_files.h"
#include "core/reconstruction/reconstruction_method.h"
#include "geometry/cancellation.h"

namespace meshinv::evaluation {

// The turntable views (of 12: 0°, 120°, 240°) a grid row shows (grid_row.png, report's grid.png).
inline constexpr int kGridViews[] = {0, 4, 8};

struct ItemSettings {
  bool dataset_camera = true;  // the dataset camera starts the inversion; else estimated
  // The reconstruction's mask: the manifest's; else the photo's own (alpha or segmented, as
  // reconstruct without --mask). The ground-truth metrics always use the manifest's.
  bool dataset_mask = true;
  ReconstructionMetricsOptions metrics;
  reconstruction::ReconstructionOutputOptions output;
  std::optional<FidNetwork> fid;  // with --inception: the items' features
  Cancellation cancellation;      // polled by the reconstruction and between rows
};

// Evaluates `row` (paths relative to `root`) into `folder`: the reconstruction's files, the
// metric pictures (novel_views.png, grid_row.png, inception_features.npy with FID) and item.json
// are staged in one StagingFolder and committed once, item.json (the done marker) last; nothing
// appears when any step fails (finding F7). `template_arrays`: the method's template as arrays.
// Returns the record. Throws meshinv::Error naming the file for bad input (Cancelled when
// settings.cancellation is set); other exceptions pass through.
nlohmann::ordered_json evaluate_item(reconstruction::ReconstructionMethod& method,
                                     const MeshArrays& template_arrays,
                                     const dataset::DatasetRow& row, const std::string& root,
                                     const std::string& folder, ItemSettings& settings);

}  // namespace meshinv::evaluation
