#pragma once
// One run of `meshinv dataset render` (docs/datasets.md): the table's assets of the split
// prepared under OUT/assets/, their items planned (finished ones kept), rendered, then the
// manifest, the sample contact sheet, the canonical views and OUT/report.json written. The front
// end only parses the options, shows progress and prints.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/dataset/split.h"
#include "geometry/assets/asset_table.h"
#include "geometry/cancellation.h"

namespace meshinv::dataset {

struct DatasetRunSettings {
  std::string assets, table, photos;  // the assets folder, its table, the background photos
  std::string backgrounds = "mixed";  // plain | photos | mixed
  std::vector<AssetEntry> entries;    // the table's rows
  std::filesystem::path out;
  int views = 0, size = 256, threads = 1;
  uint32_t seed = 0;
  Split split = Split::all;
  Cancellation cancellation;  // polled before each item
};

// What the front end shows while the run goes.
struct DatasetRunHooks {
  // An asset ("asset <id>") or an item ("<id>") left out, with the reason.
  std::function<void(const std::string& what, const std::string& reason)> skipped;
  // Rendering starts: `pending` items to render.
  std::function<void(int pending)> rendering;
  // `count` items rendered in `seconds` (called from the rendering threads).
  std::function<void(int count, double seconds)> progress;
};

struct DatasetRunCounts {
  size_t items = 0;  // planned, the skipped ones included
  int rendered = 0, resumed = 0, train = 0, val = 0;
  size_t skipped = 0;  // skipped rows of the manifest
};

// The asset table of `assets` when none is given: ASSETS_DIR/cars.csv, else the source tree's
// samples/datasets/cars.csv.
std::string default_asset_table(const std::string& assets);

DatasetRunCounts run_dataset(const DatasetRunSettings& settings, const DatasetRunHooks& hooks);

}  // namespace meshinv::dataset
