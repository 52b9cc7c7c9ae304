#pragma once
// An asset of `meshinv dataset render` ready to render: imported and canonicalised once into
// OUT/assets/<id>/mesh.obj + mesh.png (a later run reads those back instead of importing again),
// as two-sided render arrays and a [0, 1] texture, with the figures the report lists.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "geometry/assets/asset_table.h"
#include "geometry/image_io.h"
#include "geometry/mesh_arrays.h"
#include "geometry/planar_map.h"

namespace meshinv::dataset {

struct PreparedAsset {
  AssetEntry entry;
  std::string reason;  // why the asset cannot be used; empty when usable
  MeshArrays mesh;     // two-sided, canonical frame
  PlanarMap texture;   // [0, 1]
  nlohmann::ordered_json info;
};

// The canonical mesh file of asset `id` in the dataset folder `output`, relative to it.
std::string asset_mesh_file(const std::string& id);

// Never throws for the asset's own problem (a meshinv::Error goes into `reason`).
PreparedAsset prepare_dataset_asset(const AssetEntry& entry, const std::string& assets_folder,
                                    const std::string& output);

// Pictures of every usable asset at fixed views, four each: side (the canonical pose without
// its roll), front, three-quarter from above, and the evaluation turntable's canonical pose R0;
// two assets per row.
Image canonical_views_sheet(const std::vector<PreparedAsset>& assets, int size);

}  // namespace meshinv::dataset
