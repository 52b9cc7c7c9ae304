#pragma once
// One entry of an asset table made ready for rendering: imported (asset_import.h), checked, and
// placed in the canonical frame (canonical_frame.h).
#include <string>

#include "geometry/assets/asset_import.h"
#include "geometry/assets/asset_table.h"
#include "geometry/assets/canonical_frame.h"

namespace meshinv {

struct CanonicalAsset {
  ImportedAsset imported;  // mesh now in the canonical frame
  CanonicalPlacement placement;
  SymmetryError symmetry;
  double surface_area = 0;  // canonical units²
};

// Imports `entry.source` under `assets_folder`, rejects degenerate geometry, canonicalises.
// Throws meshinv::Error naming the file and the problem (missing, unreadable, no UVs, zero
// area, …): a dataset run skips the asset with that message.
CanonicalAsset prepare_canonical_asset(const AssetEntry& entry, const std::string& assets_folder);

}  // namespace meshinv
