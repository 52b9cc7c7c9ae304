#include "core/dataset/prepared_asset.h"

#include <chrono>
#include <filesystem>

#include "core/dataset/dataset_view.h"
#include "core/dataset/random_view.h"
#include "core/render/turntable.h"
#include "geometry/assets/canonical_asset.h"
#include "geometry/contact_sheet.h"
#include "geometry/error.h"
#include "geometry/mesh_io.h"

namespace meshinv::dataset {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// The canonical asset of an earlier run, read back.
void read_prepared(const fs::path& folder, Mesh& mesh, Image& texture) {
  const fs::path mesh_path = folder / "mesh.obj";
  MeshFile file = read_mesh(mesh_path.string());
  if (!file.has_wedge_uvs) throw file_error(mesh_path.string(), "has no UVs");
  mesh = std::move(file.mesh);
  texture = read_image((folder / "mesh.png").string());
}

// Imports and canonicalises the asset, writes its canonical mesh and records how.
void import_asset(const AssetEntry& entry, const std::string& assets_folder, const fs::path& folder,
                  Mesh& mesh, Image& texture, nlohmann::ordered_json& info) {
  CanonicalAsset asset = prepare_canonical_asset(entry, assets_folder);
  fs::create_directories(folder);
  write_textured_mesh((folder / "mesh.obj").string(), asset.imported.mesh, asset.imported.texture);
  mesh = std::move(asset.imported.mesh);
  texture = std::move(asset.imported.texture);
  info["materials"] = asset.imported.materials;
  info["textured_materials"] = asset.imported.textured_materials;
  info["isolated_faces"] = asset.imported.isolated_faces;
  info["notes"] = asset.imported.notes;
  info["scale"] = asset.placement.scale;
  info["centre"] = {asset.placement.centre.x(), asset.placement.centre.y(),
                    asset.placement.centre.z()};
  info["symmetry_error_mean"] = asset.symmetry.mean;
  info["symmetry_error_max"] = asset.symmetry.max;
  info["surface_area"] = asset.surface_area;
}

}  // namespace

std::string asset_mesh_file(const std::string& id) { return "assets/" + id + "/mesh.obj"; }

PreparedAsset prepare_dataset_asset(const AssetEntry& entry, const std::string& assets_folder,
                                    const std::string& output) {
  PreparedAsset p;
  p.entry = entry;
  const auto start = Clock::now();
  const fs::path folder = fs::path(output) / "assets" / entry.id;
  try {
    Mesh mesh;
    Image texture;
    if (fs::exists(folder / "mesh.obj") && fs::exists(folder / "mesh.png")) {
      read_prepared(folder, mesh, texture);
      p.info["reused"] = true;
    } else {
      import_asset(entry, assets_folder, folder, mesh, texture, p.info);
      p.info["reused"] = false;
    }
    p.info["vertices"] = mesh.n_vertices();
    p.info["faces"] = mesh.n_faces();
    p.info["texture_size"] = {texture.width, texture.height};
    p.mesh = two_sided(extract_mesh_arrays(mesh));
    p.texture = unit_texture(texture);
  } catch (const Error& error) {
    p.reason = error.what();
  }
  p.info["id"] = entry.id;
  p.info["source"] = entry.source;
  p.info["split"] = entry.split;
  p.info["seconds"] = std::chrono::duration<double>(Clock::now() - start).count();
  if (!p.reason.empty()) p.info["skipped"] = p.reason;
  return p;
}

Image canonical_views_sheet(const std::vector<PreparedAsset>& assets, int size) {
  render::Renderer renderer(dataset_render_settings(size));
  Image white(size, size, 3);
  std::fill(white.pixels.begin(), white.pixels.end(), 1.0f);
  std::vector<Image> pictures;
  for (const PreparedAsset& a : assets) {
    if (!a.reason.empty()) continue;
    std::vector<WeakPerspectiveCamera<float>> cameras(4);
    cameras[0].quaternion = view_quaternion(0, 0);
    cameras[1].quaternion = view_quaternion(270, 0);
    cameras[2].quaternion = view_quaternion(45, 25);
    cameras[3].quaternion = render::turntable_canonical_quaternion();
    for (auto& camera : cameras) {
      camera.scale = render::kTurntableScale;
      pictures.push_back(render_dataset_view(renderer, a.mesh, a.texture, camera, white).photo);
    }
  }
  return contact_sheet(pictures, 8);
}

}  // namespace meshinv::dataset
