#include "core/dataset/dataset_render.h"

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "core/dataset/dataset_view.h"
#include "core/dataset/item_seed.h"
#include "core/dataset/random_view.h"
#include "geometry/camera_json.h"
#include "geometry/error.h"

namespace meshinv::dataset {
namespace {

namespace fs = std::filesystem;

DatasetItem planned_item(const PreparedAsset& p, size_t asset, int view, const fs::path& out) {
  char suffix[16];
  std::snprintf(suffix, sizeof suffix, "_%04d", view);
  DatasetItem item;
  item.asset = asset;
  item.view = view;
  DatasetRow& row = item.row;
  row.id = p.entry.id + suffix;
  row.split = p.entry.split;
  row.asset = p.entry.id;
  row.class_index = 0;
  if (!p.reason.empty()) {
    row.status = "skipped";
    row.reason = "asset: " + p.reason;
    return item;
  }
  row.photo = "photos/" + row.id + ".png";
  row.mask = "masks/" + row.id + ".png";
  row.camera = "cameras/" + row.id + ".json";
  row.gt_mesh = asset_mesh_file(p.entry.id);
  item.done =
      fs::exists(out / row.photo) && fs::exists(out / row.mask) && fs::exists(out / row.camera);
  return item;
}

void render_item(render::Renderer& renderer, const DatasetItem& item, const PreparedAsset& asset,
                 const Backgrounds& backgrounds, const DatasetRenderSettings& settings) {
  const fs::path out = settings.output;
  std::mt19937 rng = item_rng(settings.seed, asset.entry.id, item.view);
  const View view = sample_view(asset.mesh.vertices, {}, rng);
  const Image background = backgrounds.draw(settings.size, rng);
  const ViewImages images =
      render_dataset_view(renderer, asset.mesh, asset.texture, view.camera, background);
  if (images.covered_pixels == 0) throw Error("the object covers no pixel");
  write_image((out / item.row.photo).string(), images.photo);
  write_image((out / item.row.mask).string(), images.mask);
  write_camera_json((out / item.row.camera).string(), view.camera);
}

}  // namespace

std::vector<DatasetItem> plan_dataset_items(const std::vector<PreparedAsset>& assets, int views,
                                            const std::string& output) {
  std::vector<DatasetItem> items;
  for (size_t a = 0; a < assets.size(); ++a) {
    for (int k = 0; k < views; ++k) items.push_back(planned_item(assets[a], a, k, output));
  }
  return items;
}

void render_dataset_items(std::vector<DatasetItem>& items, const std::vector<PreparedAsset>& assets,
                          const Backgrounds& backgrounds, const DatasetRenderSettings& settings,
                          const std::function<void(int)>& progress) {
  std::vector<size_t> pending;
  for (size_t i = 0; i < items.size(); ++i) {
    if (!items[i].done && items[i].row.status == "ok") pending.push_back(i);
  }
  std::atomic<size_t> next{0};
  std::atomic<int> finished{0};
  auto worker = [&] {
    render::Renderer renderer(dataset_render_settings(settings.size));
    for (size_t n = next++; n < pending.size() && !settings.cancellation.requested(); n = next++) {
      DatasetItem& item = items[pending[n]];
      try {
        render_item(renderer, item, assets[item.asset], backgrounds, settings);
      } catch (const Error& error) {
        item.failure = error.what();
      }
      progress(++finished);
    }
  };
  std::vector<std::thread> pool;
  const int threads = std::min<int>(settings.threads, int(std::max<size_t>(1, pending.size())));
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  settings.cancellation.throw_if_requested();
}

std::vector<DatasetRow> dataset_rows(const std::vector<DatasetItem>& items) {
  std::vector<DatasetRow> rows;
  for (const DatasetItem& item : items) {
    DatasetRow row = item.row;
    if (!item.failure.empty()) {
      row.status = "skipped";
      row.reason = item.failure;
      row.photo = row.mask = row.camera = "";
    }
    rows.push_back(row);
  }
  return rows;
}

}  // namespace meshinv::dataset
