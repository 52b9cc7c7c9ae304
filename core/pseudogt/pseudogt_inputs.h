#pragma once
// What a pseudo-GT build works on (docs/pseudogt.md): its settings and the dataset manifest's
// rows (core/dataset/dataset_manifest.h) it turns into items of the set (pseudogt_set.h).
#include <filesystem>
#include <string>
#include <vector>

#include "geometry/cancellation.h"
#include "core/dataset/split.h"
#include "core/pseudogt/mesh_fit.h"
#include "geometry/mesh.h"

namespace meshinv::pseudogt {

// One mesh per asset fitted to all its pictures, or one per picture.
enum class ShapeFit { per_asset, per_view };

// "per-asset" or "per-view".
const char* shape_fit_name(ShapeFit fit);
// The word shape_fit_name writes; anything else is a meshinv::Error naming the option --shape-fit.
ShapeFit parse_shape_fit(const std::string& text);

struct PseudoGtSettings {
  std::filesystem::path output;  // the set's folder
  int resolution = 512;          // texture side
  bool compare_visibility = false;
  ShapeFit shape_fit = ShapeFit::per_asset;
  Mesh template_mesh;
  MeshFitOptions fit;
  // Polled before each item or asset; a request stops the build with Cancelled after the
  // running fits end (throwing inside the OpenMP loop would end the process).
  Cancellation cancellation;
};

// A dataset manifest row, its paths resolved against the manifest's folder.
struct PseudoGtInput {
  int row = 0;  // in the manifest, 1 = the first after the header
  std::string id, asset, photo, mask, camera, gt_mesh;
  int class_index = 0;
  std::string dataset_status, dataset_reason;
};

// The rows of `split`, in manifest order.
std::vector<PseudoGtInput> read_pseudogt_inputs(const std::string& manifest, dataset::Split split);

// Why a row is not made before any fit (the dataset skipped it; its id, or in a per-asset fit its
// asset, cannot name a file); empty when it is work.
std::string refusal(const PseudoGtInput& input, ShapeFit shape_fit);

std::filesystem::path item_folder(const PseudoGtSettings& s, const PseudoGtInput& input);
std::filesystem::path asset_record_path(const PseudoGtSettings& s, const std::string& asset);

}  // namespace meshinv::pseudogt
