// meshinv dataset render: a category dataset from real 3D assets (docs/datasets.md). Each asset
// of the table is imported, canonicalised and written once under OUT/assets/<id>/; then N random
// views of it are rendered with Lambert shading over plain or photo backgrounds: photo, mask,
// camera per view, a manifest, a contact sheet and a JSON report. Threads render whole items
// (one renderer each); an item's randomness depends only on the seed, the asset and the view
// index, so reruns, resumed runs and any thread count give the same files.
#include <atomic>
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
#include "core/dataset/dataset_view.h"
#include "core/dataset/random_view.h"
#include "core/render/turntable.h"
#include "geometry/assets/canonical_asset.h"
#include "geometry/atomic_output.h"
#include "geometry/camera_json.h"
#include "geometry/contact_sheet.h"
#include "geometry/error.h"
#include "geometry/mesh_io.h"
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

struct PreparedAsset {
  AssetEntry entry;
  std::string reason;  // empty when usable
  MeshArrays mesh;     // two-sided, canonical frame
  PlanarMap texture;   // [0, 1]
  Json info;
};

std::string default_table(const std::string& assets) {
  const fs::path beside = fs::path(assets) / "cars.csv";
  if (fs::exists(beside)) return beside.string();
  return (fs::path(MESHINV_SAMPLES_DIR) / "datasets" / "cars.csv").string();
}

// FNV-1a of the asset id: part of each item's seed, so items do not depend on the table order.
uint32_t id_hash(const std::string& id) {
  uint32_t h = 2166136261u;
  for (const unsigned char c : id) h = (h ^ c) * 16777619u;
  return h;
}

std::mt19937 item_rng(uint32_t seed, const std::string& asset, int view) {
  std::seed_seq sequence{seed, id_hash(asset), uint32_t(view)};
  return std::mt19937(sequence);
}

// The canonical asset as a mesh file under OUT/assets/<id>/ (written once; a later run reads it
// back instead of importing again), and its render arrays.
PreparedAsset prepare(const AssetEntry& entry, const std::string& assets, const fs::path& out) {
  PreparedAsset p;
  p.entry = entry;
  const auto start = Clock::now();
  const fs::path folder = out / "assets" / entry.id;
  const fs::path mesh_path = folder / "mesh.obj";
  try {
    Mesh mesh;
    Image texture;
    if (fs::exists(mesh_path) && fs::exists(folder / "mesh.png")) {
      MeshFile file = read_mesh(mesh_path.string());
      if (!file.has_wedge_uvs) throw file_error(mesh_path.string(), "has no UVs");
      mesh = std::move(file.mesh);
      texture = read_image((folder / "mesh.png").string());
      p.info["reused"] = true;
    } else {
      CanonicalAsset asset = prepare_canonical_asset(entry, assets);
      fs::create_directories(folder);
      write_textured_mesh(mesh_path.string(), asset.imported.mesh, asset.imported.texture);
      mesh = std::move(asset.imported.mesh);
      texture = std::move(asset.imported.texture);
      p.info["materials"] = asset.imported.materials;
      p.info["textured_materials"] = asset.imported.textured_materials;
      p.info["isolated_faces"] = asset.imported.isolated_faces;
      p.info["notes"] = asset.imported.notes;
      p.info["scale"] = asset.placement.scale;
      p.info["centre"] = {asset.placement.centre.x(), asset.placement.centre.y(),
                          asset.placement.centre.z()};
      p.info["symmetry_error_mean"] = asset.symmetry.mean;
      p.info["symmetry_error_max"] = asset.symmetry.max;
      p.info["surface_area"] = asset.surface_area;
      p.info["reused"] = false;
    }
    p.info["vertices"] = mesh.n_vertices();
    p.info["faces"] = mesh.n_faces();
    p.info["texture_size"] = {texture.width, texture.height};
    p.mesh = dataset::two_sided(extract_mesh_arrays(mesh));
    p.texture = dataset::unit_texture(texture);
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

// Pictures of every usable asset at fixed views, four each: side (the canonical pose without
// its roll), front, three-quarter from above, and the evaluation turntable's canonical pose R0.
Image canonical_sheet(const std::vector<PreparedAsset>& assets, int size) {
  render::Renderer renderer(dataset::dataset_render_settings(size));
  Image white(size, size, 3);
  std::fill(white.pixels.begin(), white.pixels.end(), 1.0f);
  std::vector<Image> pictures;
  for (const PreparedAsset& a : assets) {
    if (!a.reason.empty()) continue;
    std::vector<WeakPerspectiveCamera<float>> cameras(4);
    cameras[0].quaternion = dataset::view_quaternion(0, 0);
    cameras[1].quaternion = dataset::view_quaternion(270, 0);
    cameras[2].quaternion = dataset::view_quaternion(45, 25);
    cameras[3].quaternion = render::turntable_canonical_quaternion();
    for (auto& camera : cameras) {
      camera.scale = render::kTurntableScale;
      pictures.push_back(
          dataset::render_dataset_view(renderer, a.mesh, a.texture, camera, white).photo);
    }
  }
  return contact_sheet(pictures, 8);  // two assets per row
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
  if (args.positionals().size() != 1)
    throw Error(std::string("expected one ASSETS_DIR\n") + kUsage);
  const std::string assets = args.positionals()[0];
  if (!fs::is_directory(assets)) throw file_error(assets, "assets folder does not exist");
  const fs::path out = args.require("output");
  const int views = args.get_int("views", 0);
  if (views < 1 || views > 9999) throw Error("option --views must be in [1, 9999]");
  const int size = args.get_int("size", 256);
  if (size < 16 || size > 4096) throw Error("option --size must be in [16, 4096]");
  const uint32_t seed = uint32_t(args.get_int("seed", 0));
  const dataset::BackgroundKind kind =
      dataset::parse_background_kind(args.get("backgrounds").value_or("mixed"));
  const std::string split = args.get("split").value_or("all");
  if (split != "train" && split != "val" && split != "all") {
    throw Error("option --split: choose train, val or all, not '" + split + "'");
  }
  const int threads =
      args.get_int("threads", int(std::max(1u, std::thread::hardware_concurrency())));
  if (threads < 1 || threads > 256) throw Error("option --threads must be in [1, 256]");
  const std::string table_path = args.get("table").value_or(default_table(assets));
  const std::vector<AssetEntry> table = read_asset_table(table_path);
  const std::string photo_folder =
      args.get("photos").value_or((fs::path(assets) / "backgrounds").string());
  const dataset::Backgrounds backgrounds(kind, dataset::find_background_photos(photo_folder));

  const auto start = Clock::now();
  for (const char* sub : {"", "photos", "masks", "cameras", "assets"}) {
    fs::create_directories(out / sub);
  }

  // Assets, in table order.
  std::vector<PreparedAsset> prepared;
  for (const AssetEntry& entry : table) {
    if (split != "all" && entry.split != split) continue;
    prepared.push_back(prepare(entry, assets, out));
    if (!prepared.back().reason.empty()) {
      std::cerr << "meshinv dataset: skipping asset " << entry.id << ": " << prepared.back().reason
                << "\n";
    }
  }
  const double asset_seconds = std::chrono::duration<double>(Clock::now() - start).count();

  // Items: an item whose photo, mask and camera exist is finished (the camera is written last).
  struct Item {
    size_t asset;
    int view;
    dataset::DatasetRow row;
    bool done = false;
  };
  std::vector<Item> items;
  std::vector<size_t> pending;
  for (size_t a = 0; a < prepared.size(); ++a) {
    const PreparedAsset& p = prepared[a];
    for (int k = 0; k < views; ++k) {
      char suffix[8];
      std::snprintf(suffix, sizeof suffix, "_%04d", k);
      Item item{a, k, {}, false};
      dataset::DatasetRow& row = item.row;
      row.id = p.entry.id + suffix;
      row.split = p.entry.split;
      row.asset = p.entry.id;
      row.class_index = 0;
      if (!p.reason.empty()) {
        row.status = "skipped";
        row.reason = "asset: " + p.reason;
      } else {
        row.photo = "photos/" + row.id + ".png";
        row.mask = "masks/" + row.id + ".png";
        row.camera = "cameras/" + row.id + ".json";
        row.gt_mesh = "assets/" + p.entry.id + "/mesh.obj";
        item.done = fs::exists(out / row.photo) && fs::exists(out / row.mask) &&
                    fs::exists(out / row.camera);
        if (!item.done) pending.push_back(items.size());
      }
      items.push_back(item);
    }
  }
  const int resumed =
      int(std::count_if(items.begin(), items.end(), [](const Item& i) { return i.done; }));

  // Rendering: each thread takes the next pending item.
  const auto render_start = Clock::now();
  std::atomic<size_t> next{0};
  std::atomic<int> finished{0};
  std::vector<std::string> failures(items.size());
  std::vector<std::string> background_of(items.size());
  ProgressBar bar("render", int(pending.size()), args.has("quiet"));
  auto worker = [&] {
    render::Renderer renderer(dataset::dataset_render_settings(size));
    for (size_t n = next++; n < pending.size(); n = next++) {
      if (cli_cancellation().requested()) break;  // no throw out of a worker thread
      Item& item = items[pending[n]];
      const PreparedAsset& asset = prepared[item.asset];
      try {
        std::mt19937 rng = item_rng(seed, asset.entry.id, item.view);
        const dataset::View view = dataset::sample_view(asset.mesh.vertices, {}, rng);
        const Image background = backgrounds.draw(size, rng, &background_of[pending[n]]);
        const dataset::ViewImages images = dataset::render_dataset_view(
            renderer, asset.mesh, asset.texture, view.camera, background);
        if (images.covered_pixels == 0) throw Error("the object covers no pixel");
        write_image((out / item.row.photo).string(), images.photo);
        write_image((out / item.row.mask).string(), images.mask);
        write_camera_json((out / item.row.camera).string(), view.camera);
      } catch (const Error& error) {
        failures[pending[n]] = error.what();
      }
      const int count = ++finished;
      const double seconds = std::chrono::duration<double>(Clock::now() - render_start).count();
      char note[48];
      std::snprintf(note, sizeof note, "%.1f images/s", count / std::max(seconds, 1e-9));
      bar.update(count, note);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::min<int>(threads, int(std::max<size_t>(1, pending.size()))); ++t) {
    pool.emplace_back(worker);
  }
  for (std::thread& t : pool) t.join();
  cli_cancellation().throw_if_requested();
  const double render_seconds = std::chrono::duration<double>(Clock::now() - render_start).count();

  // Manifest, report, sample sheet.
  std::vector<dataset::DatasetRow> rows;
  Json skipped = Json::array();
  std::map<std::string, int> counts{{"train", 0}, {"val", 0}};
  std::vector<Image> sheet;
  for (size_t i = 0; i < items.size(); ++i) {
    dataset::DatasetRow row = items[i].row;
    if (!failures[i].empty()) {
      row.status = "skipped";
      row.reason = failures[i];
      row.photo = row.mask = row.camera = "";
      std::cerr << "meshinv dataset: skipping " << row.id << ": " << failures[i] << "\n";
    }
    if (row.status == "ok") {
      ++counts[row.split];
      if (int(sheet.size()) < kSheetItems && i % size_t(std::max(1, views / 2)) == 0) {
        sheet.push_back(read_image((out / row.photo).string()));
      }
    } else {
      skipped.push_back({{"id", row.id}, {"reason", row.reason}});
    }
    rows.push_back(row);
  }
  dataset::write_dataset_manifest((out / "manifest.csv").string(), rows);
  if (!sheet.empty())
    write_image((out / "contact_sheet.png").string(), contact_sheet(sheet, kSheetColumns));
  if (std::any_of(prepared.begin(), prepared.end(),
                  [](const PreparedAsset& p) { return p.reason.empty(); })) {
    write_image((out / "assets" / "canonical_views.png").string(), canonical_sheet(prepared, 96));
  }

  const int rendered =
      int(pending.size()) - int(std::count_if(failures.begin(), failures.end(),
                                              [](const std::string& f) { return !f.empty(); }));
  Json asset_info = Json::array();
  for (const PreparedAsset& p : prepared) asset_info.push_back(p.info);
  Json report = {
      {"command", "dataset render"},
      {"assets_folder", assets},
      {"table", table_path},
      {"options",
       {{"views", views},
        {"size", size},
        {"seed", seed},
        {"backgrounds", args.get("backgrounds").value_or("mixed")},
        {"background_photos", backgrounds.photo_count()},
        {"split", split},
        {"threads", threads}}},
      {"counts",
       {{"items", items.size()},
        {"ok", counts["train"] + counts["val"]},
        {"train", counts["train"]},
        {"val", counts["val"]},
        {"rendered", rendered},
        {"resumed", resumed},
        {"skipped", skipped.size()}}},
      {"timings",
       {{"assets_seconds", asset_seconds},
        {"render_seconds", render_seconds},
        {"images_per_second", rendered > 0 ? rendered / std::max(render_seconds, 1e-9) : 0.0},
        {"total_seconds", std::chrono::duration<double>(Clock::now() - start).count()}}},
      {"assets", asset_info},
      {"skipped", skipped},
  };
  {
    StagedOutput staged;
    std::ofstream(staged.stage((out / "report.json").string())) << report.dump(2) << "\n";
    staged.commit();
  }
  std::cout << "wrote " << (out / "manifest.csv").string() << ": " << counts["train"] << " train + "
            << counts["val"] << " val items (" << rendered << " rendered, " << resumed << " kept), "
            << skipped.size() << " skipped\n";
  if (counts["train"] + counts["val"] == 0) {
    std::cerr << "meshinv dataset: error: no item could be rendered (see the skipped reasons)\n";
    return 1;
  }
  return 0;
}

}  // namespace meshinv::cli
