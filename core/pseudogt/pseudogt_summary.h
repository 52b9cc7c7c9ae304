#pragma once
// The set-level files of a pseudo-GT build, written all or nothing (staged, then committed):
// manifest.csv (pseudogt_set.h), report.json (settings, summary, per item and per asset figures,
// with shape metrics the comparison against each asset's gt_mesh), contact_sheet.png (photo |
// fitted mesh | partial texture of items spread over the set) and, with shape metrics,
// shapes.png. Or a shard's record (pseudogt_set.h's shards/<i>-of-<N>/): the manifest and report
// of the shard's rows only, from which `meshinv pseudogt join` (pseudogt_join.h) writes the
// set's files with this same function.
#include <optional>
#include <string>
#include <vector>

#include "core/dataset/split.h"
#include "core/pseudogt/asset_shapes.h"
#include "core/pseudogt/pseudogt_builder.h"
#include "core/scaleout/shard.h"

namespace meshinv::pseudogt {

// What the report names besides the settings.
struct SummaryOptions {
  std::string manifest;  // the dataset manifest, as given
  dataset::Split split = dataset::Split::train;
  int template_rings = 16;
  int threads = 1;
  bool shape_metrics = false;
  int sheet_items = 16;
  // A shard's record instead of the set's files: no contact sheet and no shape metrics (they
  // span the set: the join makes them), and the report records the shard, the dataset manifest's
  // absolute path and the two options above for the join.
  std::optional<scaleout::Shard> shard;
};

struct PseudoGtSummary {
  int ok = 0, skipped = 0, resumed = 0, computed = 0;
  double mean_fit_iou = 0;
  std::vector<AssetShapeMetrics> shapes;  // with shape metrics
  int shape_assets = 0;                   // assets with shape figures
  double mean_chamfer_l2 = 0;             // over those
};

PseudoGtSummary write_pseudogt_summary(const PseudoGtSettings& s,
                                       const std::vector<PseudoGtInput>& inputs,
                                       const PseudoGtBuild& build, const SummaryOptions& options);

}  // namespace meshinv::pseudogt
