#include "core/dataset/dataset_run.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/dataset/backgrounds.h"
#include "core/dataset/dataset_manifest.h"
#include "core/dataset/dataset_render.h"
#include "core/dataset/prepared_asset.h"
#include "geometry/atomic_output.h"
#include "geometry/contact_sheet.h"
#include "geometry/elapsed.h"

namespace meshinv::dataset {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

constexpr int kSheetItems = 24;  // pictures on the sample contact sheet
constexpr int kSheetColumns = 6;

struct Timings {
  double assets = 0, render = 0, total = 0;
};

// The table's assets of the split, in table order, each prepared (or skipped, saying why).
std::vector<PreparedAsset> prepare_assets(const DatasetRunSettings& s, const DatasetRunHooks& h) {
  std::vector<PreparedAsset> prepared;
  for (const AssetEntry& entry : s.entries) {
    if (!in_split(s.split, entry.split)) continue;
    prepared.push_back(prepare_dataset_asset(entry, s.assets, s.out.string()));
    if (!prepared.back().reason.empty()) h.skipped("asset " + entry.id, prepared.back().reason);
  }
  return prepared;
}

// The manifest, the sample contact sheet and the canonical views; counts the rows per split.
void write_outputs(const DatasetRunSettings& s, const std::vector<PreparedAsset>& prepared,
                   const std::vector<DatasetRow>& rows, DatasetRunCounts& c, Json& skipped) {
  std::vector<Image> sheet;
  for (size_t i = 0; i < rows.size(); ++i) {
    const DatasetRow& row = rows[i];
    if (row.status == "ok") {
      if (row.split == "train") ++c.train;
      if (row.split == "val") ++c.val;
      if (int(sheet.size()) < kSheetItems && i % size_t(std::max(1, s.views / 2)) == 0) {
        sheet.push_back(read_image((s.out / row.photo).string()));
      }
    } else {
      skipped.push_back({{"id", row.id}, {"reason", row.reason}});
    }
  }
  c.skipped = skipped.size();
  write_dataset_manifest((s.out / "manifest.csv").string(), rows);
  if (!sheet.empty())
    write_image((s.out / "contact_sheet.png").string(), contact_sheet(sheet, kSheetColumns));
  if (std::any_of(prepared.begin(), prepared.end(),
                  [](const PreparedAsset& p) { return p.reason.empty(); })) {
    write_image((s.out / "assets" / "canonical_views.png").string(),
                canonical_views_sheet(prepared, 96));
  }
}

void write_report(const DatasetRunSettings& s, size_t photo_count,
                  const std::vector<PreparedAsset>& prepared, const DatasetRunCounts& c,
                  const Json& skipped, const Timings& t) {
  Json asset_info = Json::array();
  for (const PreparedAsset& p : prepared) asset_info.push_back(p.info);
  Json report = {
      {"command", "dataset render"},
      {"assets_folder", s.assets},
      {"table", s.table},
      {"options",
       {{"views", s.views},
        {"size", s.size},
        {"seed", s.seed},
        {"backgrounds", s.backgrounds},
        {"background_photos", photo_count},
        {"split", split_name(s.split)},
        {"threads", s.threads}}},
      {"counts",
       {{"items", c.items},
        {"ok", c.train + c.val},
        {"train", c.train},
        {"val", c.val},
        {"rendered", c.rendered},
        {"resumed", c.resumed},
        {"skipped", skipped.size()}}},
      {"timings",
       {{"assets_seconds", t.assets},
        {"render_seconds", t.render},
        {"images_per_second", c.rendered > 0 ? c.rendered / std::max(t.render, 1e-9) : 0.0},
        {"total_seconds", t.total}}},
      {"assets", asset_info},
      {"skipped", skipped},
  };
  StagedOutput staged;
  std::ofstream(staged.stage((s.out / "report.json").string())) << report.dump(2) << "\n";
  staged.commit();
}

}  // namespace

DatasetRunCounts run_dataset(const DatasetRunSettings& s, const DatasetRunHooks& hooks) {
  const Backgrounds backgrounds(parse_background_kind(s.backgrounds),
                                find_background_photos(s.photos));
  const auto start = Clock::now();
  for (const char* sub : {"", "photos", "masks", "cameras", "assets"}) {
    fs::create_directories(s.out / sub);
  }
  const std::vector<PreparedAsset> prepared = prepare_assets(s, hooks);
  Timings t;
  t.assets = seconds_since(start);

  std::vector<DatasetItem> items = plan_dataset_items(prepared, s.views, s.out.string());
  DatasetRunCounts c;
  c.items = items.size();
  int pending = 0;
  for (const DatasetItem& item : items) {
    if (item.done) ++c.resumed;
    if (!item.done && item.row.status == "ok") ++pending;
  }
  const auto render_start = Clock::now();
  hooks.rendering(pending);
  render_dataset_items(items, prepared, backgrounds,
                       {s.out.string(), s.size, s.seed, s.threads, s.cancellation},
                       [&](int count) { hooks.progress(count, seconds_since(render_start)); });
  t.render = seconds_since(render_start);
  int failed = 0;
  for (const DatasetItem& item : items) {
    if (item.failure.empty()) continue;
    ++failed;
    hooks.skipped(item.row.id, item.failure);
  }
  c.rendered = pending - failed;

  Json skipped = Json::array();
  write_outputs(s, prepared, dataset_rows(items), c, skipped);
  t.total = seconds_since(start);
  write_report(s, backgrounds.photo_count(), prepared, c, skipped, t);
  return c;
}

std::string default_asset_table(const std::string& assets) {
  const std::filesystem::path beside = std::filesystem::path(assets) / "cars.csv";
  if (std::filesystem::exists(beside)) return beside.string();
  return (std::filesystem::path(MESHINV_SAMPLES_DIR) / "datasets" / "cars.csv").string();
}

}  // namespace meshinv::dataset
