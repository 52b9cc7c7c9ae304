#include "geometry/assets/canonical_asset.h"

#include <filesystem>

#include "geometry/error.h"

namespace meshinv {
namespace {

double total_area(const Mesh& mesh) {
  double area = 0;
  for (const Mesh::FaceHandle f : mesh.faces()) area += mesh.calc_face_area(f);
  return area;
}

}  // namespace

CanonicalAsset prepare_canonical_asset(const AssetEntry& entry, const std::string& assets_folder) {
  const std::string path = (std::filesystem::path(assets_folder) / entry.source).string();
  CanonicalAsset asset;
  AssetImportOptions options;
  options.texture_override = entry.texture;
  asset.imported = import_asset(path, options);
  try {
    asset.placement = canonicalise(asset.imported.mesh, entry.rotation);
  } catch (const Error& error) {
    throw file_error(path, error.what());
  }
  asset.surface_area = total_area(asset.imported.mesh);
  if (!(asset.surface_area > 1e-8))
    throw file_error(path, "degenerate geometry: zero surface area");
  asset.symmetry = mirror_symmetry_error(asset.imported.mesh);
  return asset;
}

}  // namespace meshinv
