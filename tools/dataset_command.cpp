// meshinv dataset render: a category dataset from real 3D assets (docs/datasets.md). Each asset
// of the table is imported, canonicalised and written once under OUT/assets/<id>/; then N random
// views of it are rendered with Lambert shading over plain or photo backgrounds: photo, mask,
// camera per view, a manifest, a contact sheet and a JSON report. Threads render whole items
// (one renderer each); an item's randomness depends only on the seed, the asset and the view
// index, so reruns, resumed runs and any thread count give the same files. The stages are
// core/dataset's (prepared_asset.h, dataset_render.h); this file parses options, shows progress,
// writes the report and prints.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/dataset/backgrounds.h"
#include "core/dataset/dataset_manifest.h"
#include "core/dataset/dataset_render.h"
#include "core/dataset/prepared_asset.h"
#include "core/dataset/split.h"
#include "geometry/atomic_output.h"
#include "geometry/contact_sheet.h"
#include "geometry/error.h"
#include "tools/arguments.h"
#include "tools/cancellation_signals.h"
#include "tools/commands.h"
#include "tools/progress_bar.h"

#ifndef MESHINV_SAMPLES_DIR
#define MESHINV_SAMPLES_DIR ""
#endif

namespace meshinv::cli {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

const std::vector<OptionSpec> kOptions = {
    {"output", true, "output folder (created; a finished item in it is kept: resumable)"},
    {"views", true, "random views per asset"},
    {"size", true, "picture side in pixels (default 256)"},
    {"seed", true, "random seed (default 0)"},
    {"backgrounds", true, "plain | photos | mixed (default mixed)"},
    {"split", true, "train | val | all (default all)"},
    {"table", true,
     "asset table CSV (default: ASSETS_DIR/cars.csv, else the source tree's "
     "samples/datasets/cars.csv)"},
    {"photos", true, "folder of background photos (default ASSETS_DIR/backgrounds)"},
    {"threads", true, "render threads (default: all cores)"},
    {"quiet", false, "no progress bar"},
    {"help", false, "show this help"},
};

constexpr char kUsage[] =
    "usage: meshinv dataset render ASSETS_DIR -o OUT --views N [--size 256] [--seed S]\n"
    "       [--backgrounds plain|photos|mixed] [--split train|val|all] [--table cars.csv]\n";

constexpr int kSheetItems = 24;  // pictures on the sample contact sheet
constexpr int kSheetColumns = 6;

std::string default_table(const std::string& assets) {
  const fs::path beside = fs::path(assets) / "cars.csv";
  if (fs::exists(beside)) return beside.string();
  return (fs::path(MESHINV_SAMPLES_DIR) / "datasets" / "cars.csv").string();
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

struct Options {
  std::string assets, table, photos, backgrounds;
  std::vector<AssetEntry> entries;  // the table's rows
  fs::path out;
  int views = 0, size = 256, threads = 1;
  uint32_t seed = 0;
  dataset::Split split = dataset::Split::all;
};

Options read_options(const Arguments& args) {
  if (args.positionals().size() != 1)
    throw Error(std::string("expected one ASSETS_DIR\n") + kUsage);
  Options o;
  o.assets = args.positionals()[0];
  if (!fs::is_directory(o.assets)) throw file_error(o.assets, "assets folder does not exist");
  o.out = args.require("output");
  o.views = args.get_int("views", 0);
  if (o.views < 1 || o.views > 9999) throw Error("option --views must be in [1, 9999]");
  o.size = args.get_int("size", 256);
  if (o.size < 16 || o.size > 4096) throw Error("option --size must be in [16, 4096]");
  const int seed = args.get_int("seed", 0);
  // A negative seed used to wrap around to another uint32 seed (campaign 2026-12-18's note).
  if (seed < 0) throw Error("option --seed must be ≥ 0, got " + std::to_string(seed));
  o.seed = uint32_t(seed);
  o.backgrounds = args.get("backgrounds").value_or("mixed");
  o.split = dataset::parse_split(args.get("split").value_or("all"));
  o.threads = args.get_int("threads", int(std::max(1u, std::thread::hardware_concurrency())));
  if (o.threads < 1 || o.threads > 256) throw Error("option --threads must be in [1, 256]");
  o.table = args.get("table").value_or(default_table(o.assets));
  o.entries = read_asset_table(o.table);
  o.photos = args.get("photos").value_or((fs::path(o.assets) / "backgrounds").string());
  return o;
}

// The table's assets of the split, in table order, each prepared (or skipped, saying why).
std::vector<dataset::PreparedAsset> prepare_assets(const Options& o) {
  std::vector<dataset::PreparedAsset> prepared;
  for (const AssetEntry& entry : o.entries) {
    if (!dataset::in_split(o.split, entry.split)) continue;
    prepared.push_back(dataset::prepare_dataset_asset(entry, o.assets, o.out.string()));
    if (!prepared.back().reason.empty()) {
      std::cerr << "meshinv dataset: skipping asset " << entry.id << ": " << prepared.back().reason
                << "\n";
    }
  }
  return prepared;
}

// The manifest, the sample contact sheet and the canonical views; the rows' counts per split.
std::map<std::string, int> write_outputs(const Options& o,
                                         const std::vector<dataset::PreparedAsset>& prepared,
                                         const std::vector<dataset::DatasetRow>& rows,
                                         Json& skipped) {
  std::map<std::string, int> counts{{"train", 0}, {"val", 0}};
  std::vector<Image> sheet;
  for (size_t i = 0; i < rows.size(); ++i) {
    const dataset::DatasetRow& row = rows[i];
    if (row.status == "ok") {
      ++counts[row.split];
      if (int(sheet.size()) < kSheetItems && i % size_t(std::max(1, o.views / 2)) == 0) {
        sheet.push_back(read_image((o.out / row.photo).string()));
      }
    } else {
      skipped.push_back({{"id", row.id}, {"reason", row.reason}});
    }
  }
  dataset::write_dataset_manifest((o.out / "manifest.csv").string(), rows);
  if (!sheet.empty())
    write_image((o.out / "contact_sheet.png").string(), contact_sheet(sheet, kSheetColumns));
  if (std::any_of(prepared.begin(), prepared.end(),
                  [](const dataset::PreparedAsset& p) { return p.reason.empty(); })) {
    write_image((o.out / "assets" / "canonical_views.png").string(),
                dataset::canonical_views_sheet(prepared, 96));
  }
  return counts;
}

struct Counts {
  size_t items = 0;
  int rendered = 0, resumed = 0;
  std::map<std::string, int> splits;
};

struct Timings {
  double assets = 0, render = 0, total = 0;
};

void write_report(const Options& o, size_t photo_count,
                  const std::vector<dataset::PreparedAsset>& prepared, const Counts& c,
                  const Json& skipped, const Timings& t) {
  Json asset_info = Json::array();
  for (const dataset::PreparedAsset& p : prepared) asset_info.push_back(p.info);
  std::map<std::string, int> splits = c.splits;
  Json report = {
      {"command", "dataset render"},
      {"assets_folder", o.assets},
      {"table", o.table},
      {"options",
       {{"views", o.views},
        {"size", o.size},
        {"seed", o.seed},
        {"backgrounds", o.backgrounds},
        {"background_photos", photo_count},
        {"split", dataset::split_name(o.split)},
        {"threads", o.threads}}},
      {"counts",
       {{"items", c.items},
        {"ok", splits["train"] + splits["val"]},
        {"train", splits["train"]},
        {"val", splits["val"]},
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
  std::ofstream(staged.stage((o.out / "report.json").string())) << report.dump(2) << "\n";
  staged.commit();
}

int render_dataset(const Options& o, bool quiet) {
  const dataset::Backgrounds backgrounds(dataset::parse_background_kind(o.backgrounds),
                                         dataset::find_background_photos(o.photos));
  const auto start = Clock::now();
  for (const char* sub : {"", "photos", "masks", "cameras", "assets"}) {
    fs::create_directories(o.out / sub);
  }
  const std::vector<dataset::PreparedAsset> prepared = prepare_assets(o);
  Timings t;
  t.assets = seconds_since(start);

  std::vector<dataset::DatasetItem> items =
      dataset::plan_dataset_items(prepared, o.views, o.out.string());
  Counts c;
  c.items = items.size();
  int pending = 0;
  for (const dataset::DatasetItem& item : items) {
    if (item.done) ++c.resumed;
    if (!item.done && item.row.status == "ok") ++pending;
  }
  const auto render_start = Clock::now();
  ProgressBar bar("render", pending, quiet);
  dataset::render_dataset_items(
      items, prepared, backgrounds, {o.out.string(), o.size, o.seed, o.threads, cli_cancellation()},
      [&](int count) {
        char note[48];
        std::snprintf(note, sizeof note, "%.1f images/s",
                      count / std::max(seconds_since(render_start), 1e-9));
        bar.update(count, note);
      });
  t.render = seconds_since(render_start);
  int failed = 0;
  for (const dataset::DatasetItem& item : items) {
    if (item.failure.empty()) continue;
    ++failed;
    std::cerr << "meshinv dataset: skipping " << item.row.id << ": " << item.failure << "\n";
  }
  c.rendered = pending - failed;

  Json skipped = Json::array();
  c.splits = write_outputs(o, prepared, dataset::dataset_rows(items), skipped);
  t.total = seconds_since(start);
  write_report(o, backgrounds.photo_count(), prepared, c, skipped, t);
  std::cout << "wrote " << (o.out / "manifest.csv").string() << ": " << c.splits["train"]
            << " train + " << c.splits["val"] << " val items (" << c.rendered << " rendered, "
            << c.resumed << " kept), " << skipped.size() << " skipped\n";
  if (c.splits["train"] + c.splits["val"] == 0) {
    std::cerr << "meshinv dataset: error: no item could be rendered (see the skipped reasons)\n";
    return 1;
  }
  return 0;
}

}  // namespace

int run_dataset_command(int argc, char** argv) {
  if (argc < 3 || std::string(argv[2]) != "render") {
    if (argc >= 3 && (std::string(argv[2]) == "--help" || std::string(argv[2]) == "-h")) {
      std::cout << kUsage << usage_lines(kOptions);
      return 0;
    }
    throw Error(std::string("expected a subcommand: dataset render\n") + kUsage);
  }
  const Arguments args(argc, argv, 3, kOptions);
  if (args.has("help")) {
    std::cout << kUsage << usage_lines(kOptions);
    return 0;
  }
  return render_dataset(read_options(args), args.has("quiet"));
}

}  // namespace meshinv::cli
