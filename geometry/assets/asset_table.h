#pragma once
// The committed per-asset table of a category (samples/datasets/cars.csv): which files make the
// category, how each is turned into the canonical frame, and which split it belongs to. Columns:
//   id       unique name, used for output folders (letters, digits, '-', '_', '.')
//   source   the asset file, relative to the assets folder that scripts/fetch-assets.sh fills
//   axes     the file axes that become canonical x, y, z (canonical_frame.h), e.g. "z,x,y"
//   texture  texture for materials that name none, relative to the asset file (may be empty)
//   split    train | val (by asset, never by image)
//   note     free text (why a correction is there)
#include <Eigen/Core>
#include <string>
#include <vector>

namespace meshinv {

struct AssetEntry {
  std::string id, source, axes, texture, split, note;
  Eigen::Matrix3f rotation;  // parsed `axes`
};

// Throws meshinv::Error naming `path` and the row for a missing column, a repeated or malformed
// id, a split other than train/val, or an invalid axis mapping.
std::vector<AssetEntry> read_asset_table(const std::string& path);

}  // namespace meshinv
