#pragma once
// The items of `meshinv dataset render` (docs/datasets.md) and their rendering: N random views of
// each prepared asset, laid out as
//   OUT/photos/<asset>_<view>.png, OUT/masks/<asset>_<view>.png, OUT/cameras/<asset>_<view>.json
// (view as four digits; the camera written last, so an item whose three files exist is finished
// and kept by a rerun), rendered on parallel threads, one renderer each. Every item draws from
// its own item_rng (item_seed.h), so the files do not depend on the threads or on what was kept.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "geometry/cancellation.h"
#include "core/dataset/backgrounds.h"
#include "core/dataset/dataset_manifest.h"
#include "core/dataset/prepared_asset.h"

namespace meshinv::dataset {

struct DatasetItem {
  size_t asset = 0;  // index into the prepared assets
  int view = 0;
  DatasetRow row;       // its manifest row: paths relative to OUT, or skipped with the reason
  bool done = false;    // finished by an earlier run
  std::string failure;  // why rendering it failed (then the row is skipped)
};

// `views` items per asset, in the assets' order; an unusable asset's items are skipped rows.
// `output`: the dataset folder, where finished items are looked for.
std::vector<DatasetItem> plan_dataset_items(const std::vector<PreparedAsset>& assets, int views,
                                            const std::string& output);

struct DatasetRenderSettings {
  std::string output;  // the dataset folder (photos/, masks/, cameras/ exist)
  int size = 256;      // picture side
  uint32_t seed = 0;
  int threads = 1;
  // Polled before each item; a request stops the workers, then throws Cancelled.
  Cancellation cancellation;
};

// Renders every item that is neither done nor skipped; a meshinv::Error of one item becomes its
// `failure`. `progress(count)` is called (from the rendering threads) after each item.
void render_dataset_items(std::vector<DatasetItem>& items, const std::vector<PreparedAsset>& assets,
                          const Backgrounds& backgrounds, const DatasetRenderSettings& settings,
                          const std::function<void(int)>& progress);

// The manifest rows of the items, a failed item's row skipped with its failure.
std::vector<DatasetRow> dataset_rows(const std::vector<DatasetItem>& items);

}  // namespace meshinv::dataset
