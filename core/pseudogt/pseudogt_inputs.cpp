#include "core/pseudogt/pseudogt_inputs.h"

#include <cctype>

#include "core/dataset/dataset_manifest.h"
#include "geometry/error.h"

namespace meshinv::pseudogt {
namespace {

namespace fs = std::filesystem;

// The id names the item's folder: nothing that leaves it.
bool usable_id(const std::string& id) {
  if (id.empty() || id == "." || id == "..") return false;
  for (const char c : id) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) {
      return false;
    }
  }
  return true;
}

}  // namespace

const char* shape_fit_name(ShapeFit fit) {
  return fit == ShapeFit::per_asset ? "per-asset" : "per-view";
}

ShapeFit parse_shape_fit(const std::string& text) {
  if (text == "per-asset") return ShapeFit::per_asset;
  if (text == "per-view") return ShapeFit::per_view;
  throw Error("--shape-fit must be per-asset or per-view, got '" + text + "'");
}

std::vector<PseudoGtInput> read_pseudogt_inputs(const std::string& manifest, dataset::Split split) {
  const fs::path folder = fs::path(manifest).parent_path();
  auto resolve = [&](const std::string& p) {
    return p.empty() || fs::path(p).is_absolute() ? p : (folder / p).string();
  };
  const std::vector<dataset::DatasetRow> rows = dataset::read_dataset_manifest(manifest);
  std::vector<PseudoGtInput> inputs;
  for (size_t r = 0; r < rows.size(); ++r) {
    const dataset::DatasetRow& row = rows[r];
    if (!dataset::in_split(split, row.split)) continue;
    PseudoGtInput input;
    input.row = int(r) + 1;
    input.id = row.id;
    input.asset = row.asset;
    input.class_index = row.class_index;
    input.photo = resolve(row.photo);
    input.mask = resolve(row.mask);
    input.camera = resolve(row.camera);
    input.gt_mesh = resolve(row.gt_mesh);
    input.dataset_status = row.status;
    input.dataset_reason = row.reason;
    inputs.push_back(input);
  }
  return inputs;
}

std::string refusal(const PseudoGtInput& input, ShapeFit shape_fit) {
  if (input.dataset_status != "ok") {
    return "dataset: " + (input.dataset_reason.empty()
                              ? std::string("status ") + input.dataset_status
                              : input.dataset_reason);
  }
  if (!usable_id(input.id)) return "id '" + input.id + "' is not a usable folder name";
  if (shape_fit == ShapeFit::per_asset && !usable_id(input.asset)) {
    return "asset '" + input.asset + "' is not a usable file name";
  }
  return "";
}

fs::path item_folder(const PseudoGtSettings& s, const PseudoGtInput& input) {
  return s.output / "items" / input.id;
}

fs::path asset_record_path(const PseudoGtSettings& s, const std::string& asset) {
  return s.output / "assets" / (asset + ".json");
}

}  // namespace meshinv::pseudogt
