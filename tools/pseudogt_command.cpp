// meshinv pseudogt: the pseudo-ground-truth set of a rendered dataset (method-reference §7; format
// in docs/pseudogt.md). Fit a symmetric template deformation to the masks under the known cameras
// (one mesh per asset fitted to all its pictures, or one per picture), project each photo onto the
// template's UV layout (the generator's full texture layout) with Embree visibility, write
// texture, mesh map, camera, photo and mask. Assets (or items) run in parallel, finished ones are
// kept on a rerun, bad items are skipped with their reason.
#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>

#include "core/dataset/dataset_manifest.h"
#include "core/pseudogt/gradient_visibility.h"
#include "core/pseudogt/mesh_fit.h"
#include "core/pseudogt/visibility_agreement.h"
#include "core/render/renderer.h"
#include "geometry/atomic_output.h"
#include "geometry/camera_json.h"
#include "geometry/contact_sheet.h"
#include "geometry/csv.h"
#include "geometry/error.h"
#include "geometry/image_io.h"
#include "geometry/npy.h"
#include "geometry/template_sphere.h"
#include "geometry/texture_projection.h"
#include "tools/arguments.h"
#include "tools/cancellation_signals.h"
#include "tools/commands.h"
#include "tools/pseudogt_shapes.h"

namespace meshinv::cli {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using Clock = std::chrono::steady_clock;

const std::vector<OptionSpec> kOptions = {
    {"output", true, "output folder of the pseudo-GT set (created; finished items are kept)"},
    {"resolution", true, "texture side in texels (default 512; 128 for small models)"},
    {"split", true, "which dataset split: train (default), val or all"},
    {"fit-iterations", true,
     "Adam iterations of the mesh fit (default 300 per-asset, 150 per-view)"},
    {"fit-rate", true, "Adam learning rate of the mesh fit (default 0.01)"},
    {"fit-smoothness", true, "weight of the smoothness term of the mesh fit (default 0.005)"},
    {"fit-size", true, "crop size the mesh fit renders at (default 128)"},
    {"template-rings", true, "template sphere: 16 (CUB, default) or 31 (cars) rings"},
    {"shape-fit", true,
     "per-asset (default: one mesh per asset, fitted to all its pictures) or per-view (one mesh "
     "per picture)"},
    {"fit-views", true, "per-asset: views per Adam step of the mesh fit (default 8)"},
    {"seed", true, "per-asset: seed of the views drawn per step (default 1)"},
    {"shape-metrics", false,
     "Chamfer-L2 and F-score of the pseudo-GT meshes against each asset's gt_mesh, in report.json "
     "and shapes.png"},
    {"threads", true, "items processed in parallel (default: all cores)"},
    {"compare-visibility", false,
     "also compute the reference's gradient visibility (1024² render) and report the agreement"},
    {"sheet-items", true, "items on the contact sheet (default 16)"},
    {"quiet", false, "no progress bar"},
    {"help", false, "show this help"},
};

constexpr char kUsage[] =
    "usage: meshinv pseudogt MANIFEST.csv -o pgt/ [--resolution 512] [--split train]\n"
    "       [--shape-fit per-asset|per-view] [--fit-iterations N] [--threads N]\n"
    "       [--compare-visibility] [--shape-metrics]\n";

const std::vector<std::string> kManifestHeader = {
    "id",    "asset", "class",   "texture",          "mesh_map", "camera",
    "photo", "mask",  "fit_iou", "visible_fraction", "status",   "reason"};
constexpr int kSheetCell = 160;  // pixels per contact-sheet picture
constexpr int kShapeCell = 96;   // pixels per view on shapes.png
// Per-asset fits draw fit-views views per step, so one iteration costs that many per-view ones;
// more iterations than a per-view fit settle the shared outline (docs/pseudogt.md).
constexpr int kPerAssetIterations = 300;

struct Item {
  int row = 0;  // in the manifest, 1 = the first after the header
  std::string id, asset, class_text, photo, mask, camera, gt_mesh;  // dataset paths resolved
  std::string dataset_status, dataset_reason;
};

struct Outcome {
  bool ok = false, resumed = false;
  std::string reason;
  double fit_iou = 0, visible_fraction = 0;
  double fit_seconds = 0, projection_seconds = 0, total_seconds = 0;
  Json agreement;  // with --compare-visibility
};

std::string format_number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", x);
  return text;
}

// Dataset manifest rows of `split` (core/dataset/dataset_manifest.h), paths resolved.
std::vector<Item> read_dataset(const std::string& path, const std::string& split) {
  const fs::path folder = fs::path(path).parent_path();
  auto resolve = [&](const std::string& p) {
    return p.empty() || fs::path(p).is_absolute() ? p : (folder / p).string();
  };
  const std::vector<dataset::DatasetRow> rows = dataset::read_dataset_manifest(path);
  std::vector<Item> items;
  for (size_t r = 0; r < rows.size(); ++r) {
    const dataset::DatasetRow& row = rows[r];
    if (split != "all" && row.split != split) continue;
    Item item;
    item.row = int(r) + 1;
    item.id = row.id;
    item.asset = row.asset;
    item.class_text = std::to_string(row.class_index);
    item.photo = resolve(row.photo);
    item.mask = resolve(row.mask);
    item.camera = resolve(row.camera);
    item.gt_mesh = resolve(row.gt_mesh);
    item.dataset_status = row.status;
    item.dataset_reason = row.reason;
    items.push_back(item);
  }
  return items;
}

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

// Nearest-neighbour picture of `image` at size × size with its RGB (alpha composited over a grey
// checkerboard, so that empty texels read as empty).
Image sheet_picture(const Image& image, int size) {
  Image out(size, size, 3);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const int sx = std::min(image.width - 1, x * image.width / size);
      const int sy = std::min(image.height - 1, y * image.height / size);
      const float a = image.channels == 4 ? image.at(sx, sy, 3) : 1.0f;
      const float checker = ((x / 8 + y / 8) % 2) ? 0.75f : 0.6f;
      for (int c = 0; c < 3; ++c) {
        const float v = image.at(sx, sy, image.channels >= 3 ? c : 0);
        out.at(x, y, c) = a * v + (1 - a) * checker;
      }
    }
  }
  return out;
}

struct Workers {
  std::unique_ptr<pseudogt::MeshFitter> fitter;
  std::unique_ptr<TextureProjector> projector;
};

enum class ShapeFit { per_asset, per_view };

const char* shape_fit_name(ShapeFit fit) {
  return fit == ShapeFit::per_asset ? "per-asset" : "per-view";
}

struct Settings {
  fs::path output;
  int resolution = 512;
  bool compare_visibility = false;
  ShapeFit shape_fit = ShapeFit::per_asset;
  Mesh template_mesh;
  pseudogt::MeshFitOptions fit;
};

fs::path item_folder(const Settings& s, const Item& item) { return s.output / "items" / item.id; }
fs::path asset_record_path(const Settings& s, const std::string& asset) {
  return s.output / "assets" / (asset + ".json");
}

// A finished item from an earlier run: its item.json (written last) and every file it lists, at
// this run's resolution and shape fit (sets from before --shape-fit existed are per-view).
std::optional<Outcome> finished_outcome(const Settings& s, const Item& item) {
  const fs::path folder = item_folder(s, item);
  std::ifstream in(folder / "item.json");
  if (!in) return std::nullopt;
  try {
    const Json j = Json::parse(in);
    for (const char* f :
         {"texture.png", "mesh_map.npy", "camera.json", "photo.png", "mask.png", "preview.png"}) {
      if (!fs::exists(folder / f)) return std::nullopt;
    }
    if (j.at("resolution").get<int>() != s.resolution) return std::nullopt;
    if (j.value("shape_fit", std::string("per-view")) != shape_fit_name(s.shape_fit)) {
      return std::nullopt;
    }
    Outcome o;
    o.ok = o.resumed = true;
    o.fit_iou = j.at("fit_iou").get<double>();
    o.visible_fraction = j.at("visible_fraction").get<double>();
    o.fit_seconds = j.at("seconds").at("fit").get<double>();
    o.projection_seconds = j.at("seconds").at("projection").get<double>();
    o.total_seconds = j.at("seconds").at("total").get<double>();
    if (j.contains("visibility_agreement")) o.agreement = j.at("visibility_agreement");
    return o;
  } catch (const std::exception&) {
    return std::nullopt;  // a damaged record: redo the item
  }
}

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// The item's photo, mask and camera, checked for the fit.
struct ViewInput {
  PhotoAndMask photo;
  WeakPerspectiveCamera<float> camera;
};

ViewInput read_view(const Item& item) {
  ViewInput input{
      read_photo_and_mask(item.photo,
                          item.mask.empty() ? std::nullopt : std::optional<std::string>(item.mask)),
      read_camera_json(item.camera)};
  if (input.photo.photo.width != input.photo.photo.height) {
    throw file_error(item.photo, "is " + std::to_string(input.photo.photo.width) + "×" +
                                     std::to_string(input.photo.photo.height) +
                                     ": the mesh fit needs square photos");
  }
  return input;
}

// What a fit gives one item: its mesh (shared by the asset's items in a per-asset fit).
struct ItemShape {
  const MatrixX3fR* vertices = nullptr;
  const PlanarMap* mesh_map = nullptr;
  double fit_iou = 0, final_fit_loss = 0, fit_seconds = 0;
};

// Projects the photo onto the item's mesh and writes the item's files (item.json last).
Outcome write_item(const Settings& s, const Item& item, const ViewInput& input,
                   const ItemShape& shape, Workers& w) {
  const auto start = Clock::now();
  const PhotoAndMask& pm = input.photo;
  const WeakPerspectiveCamera<float>& camera = input.camera;
  const MatrixX3fR& vertices = *shape.vertices;
  Outcome o;
  o.fit_seconds = shape.fit_seconds;
  const ProjectedTexture texture = w.projector->project(vertices, camera, pm.photo, pm.mask);
  o.projection_seconds = seconds_since(start);
  if (texture.filled_texels == 0) throw Error("no texel of the fitted mesh sees the photo");
  o.fit_iou = shape.fit_iou;
  o.visible_fraction = texture.visible_fraction();
  if (s.compare_visibility) {
    const MatrixX3fR ndc = project(camera, vertices);
    const std::vector<unsigned char> gradient =
        pseudogt::gradient_visibility(ndc, w.projector->mesh(), s.resolution, s.resolution,
                                      pseudogt::GradientVisibilityOptions());
    const pseudogt::VisibilityAgreement a = pseudogt::compare_visibility(
        texture.visible, gradient, w.projector->atlas(), w.projector->mesh(), ndc);
    o.agreement = {{"agreement", a.agreement()},
                   {"agreement_beyond_footprint", a.agreement_beyond_footprint()},
                   {"covered", a.covered},
                   {"both", a.both},
                   {"neither", a.neither},
                   {"embree_only", a.embree_only},
                   {"gradient_only", a.gradient_only},
                   {"footprint", a.footprint},
                   {"silhouette", a.silhouette},
                   {"other", a.other}};
  }

  const fs::path folder = item_folder(s, item);
  fs::create_directories(folder);
  StagedOutput staged;
  write_image(staged.stage((folder / "texture.png").string()), texture.texture);
  NpyArray<float> map;
  map.shape = {3, size_t(pseudogt::kMeshMapSize), size_t(pseudogt::kMeshMapSize)};
  map.values.assign(shape.mesh_map->values.data(),
                    shape.mesh_map->values.data() + shape.mesh_map->values.size());
  write_npy(staged.stage((folder / "mesh_map.npy").string()), map);
  write_camera_json(staged.stage((folder / "camera.json").string()), camera);
  write_image(staged.stage((folder / "photo.png").string()), pm.photo);
  Image mask(pm.mask.width, pm.mask.height, 1);
  for (size_t p = 0; p < mask.pixels.size(); ++p) {
    mask.pixels[p] = pm.mask.pixels[p] > kMaskThreshold ? 1.0f : 0.0f;
  }
  write_image(staged.stage((folder / "mask.png").string()), mask);
  const std::vector<Image> preview = {
      sheet_picture(pm.photo, kSheetCell),
      sheet_picture(shaded_mesh_picture(w.projector->mesh(), vertices, camera, kSheetCell),
                    kSheetCell),
      sheet_picture(texture.texture, kSheetCell)};
  write_image(staged.stage((folder / "preview.png").string()), contact_sheet(preview, 3, 2));
  o.total_seconds = o.fit_seconds + seconds_since(start);
  o.ok = true;
  Json record = {
      {"id", item.id},
      {"resolution", s.resolution},
      {"shape_fit", shape_fit_name(s.shape_fit)},
      {"fit_iou", o.fit_iou},
      {"visible_fraction", o.visible_fraction},
      {"filled_texels", texture.filled_texels},
      {"visible_texels", texture.visible_texels},
      {"covered_texels", texture.covered_texels},
      {"final_fit_loss", shape.final_fit_loss},
      {"seconds",
       {{"fit", o.fit_seconds}, {"projection", o.projection_seconds}, {"total", o.total_seconds}}}};
  if (!o.agreement.is_null()) record["visibility_agreement"] = o.agreement;
  // item.json last: its presence marks the item finished for a rerun.
  {
    std::ofstream out(staged.stage((folder / "item.json").string()));
    out << record.dump(2) << "\n";
    if (!out) throw file_error((folder / "item.json").string(), "cannot write");
  }
  staged.commit();
  return o;
}

Workers& thread_workers(const Settings& s, std::vector<Workers>& workers,
                        const TextureProjectionOptions& projection) {
  Workers& w = workers[size_t(omp_get_thread_num())];
  if (!w.fitter) {
    w.fitter = std::make_unique<pseudogt::MeshFitter>(s.template_mesh, s.fit);
    w.projector = std::make_unique<TextureProjector>(s.template_mesh, projection);
  }
  return w;
}

// Per-view shape fit: the item's own mesh.
Outcome process_view(const Settings& s, const Item& item, Workers& w) {
  const auto start = Clock::now();
  const ViewInput input = read_view(item);
  const pseudogt::MeshFit fit = w.fitter->fit(input.photo.mask, input.camera);
  ItemShape shape{&fit.vertices, &fit.mesh_map, fit.mask_iou,
                  fit.losses.empty() ? 0.0 : fit.losses.back(), seconds_since(start)};
  return write_item(s, item, input, shape, w);
}

// The per-asset record (assets/<asset>.json, written after the asset's items): fit figures and
// every item's status, so that a rerun keeps the asset when all its items are finished.
struct AssetFit {
  std::string asset;
  bool done = false, resumed = false;
  Json record;
};

// An asset finished by an earlier run: its record lists exactly `indices`' items, the ok ones
// finished. Fills their outcomes.
bool resume_asset(const Settings& s, const std::vector<Item>& items,
                  const std::vector<size_t>& indices, std::vector<Outcome>& outcomes,
                  AssetFit& fit) {
  std::ifstream in(asset_record_path(s, fit.asset));
  if (!in) return false;
  try {
    const Json record = Json::parse(in);
    if (record.at("resolution").get<int>() != s.resolution) return false;
    const Json& listed = record.at("items");
    if (listed.size() != indices.size()) return false;
    std::vector<Outcome> resumed;
    for (size_t k = 0; k < indices.size(); ++k) {
      const Item& item = items[indices[k]];
      const Json& entry = listed.at(k);
      if (entry.at("id").get<std::string>() != item.id) return false;
      if (entry.at("status").get<std::string>() == "ok") {
        std::optional<Outcome> finished = finished_outcome(s, item);
        if (!finished) return false;
        resumed.push_back(*finished);
      } else {
        Outcome o;
        o.resumed = true;
        o.reason = entry.at("reason").get<std::string>();
        resumed.push_back(o);
      }
    }
    for (size_t k = 0; k < indices.size(); ++k) outcomes[indices[k]] = resumed[k];
    fit.record = record;
    fit.done = fit.resumed = true;
    return true;
  } catch (const std::exception&) {
    return false;  // a damaged record: redo the asset
  }
}

// Per-asset shape fit: one mesh fitted to all the asset's usable views, every photo projected onto
// it. Items that cannot be read are skipped; the asset is skipped when none is left.
void process_asset(const Settings& s, const std::vector<Item>& items,
                   const std::vector<size_t>& indices, std::vector<Outcome>& outcomes,
                   AssetFit& fit, Workers& w) {
  const auto start = Clock::now();
  std::vector<pseudogt::FitView> views;
  std::vector<size_t> fitted;  // indices of the items behind `views`
  for (const size_t i : indices) {
    try {
      const ViewInput input = read_view(items[i]);
      views.push_back(w.fitter->prepare_view(input.photo.mask, input.camera));
      fitted.push_back(i);
    } catch (const std::exception& error) {
      outcomes[i].reason = error.what();
    }
  }
  Json record = {{"asset", fit.asset},
                 {"resolution", s.resolution},
                 {"shape_fit", shape_fit_name(s.shape_fit)},
                 {"views", views.size()}};
  if (!views.empty()) {
    const pseudogt::MeshFit shared = w.fitter->fit(views);
    const double fit_seconds = seconds_since(start);
    const double final_loss = shared.losses.empty() ? 0.0 : shared.losses.back();
    for (size_t k = 0; k < fitted.size(); ++k) {
      const size_t i = fitted[k];
      try {
        const ItemShape shape{&shared.vertices, &shared.mesh_map, shared.view_mask_ious[k],
                              final_loss, fit_seconds / double(fitted.size())};
        outcomes[i] = write_item(s, items[i], read_view(items[i]), shape, w);
      } catch (const std::exception& error) {
        outcomes[i] = Outcome();
        outcomes[i].reason = error.what();
      }
    }
    const auto [lo, hi] =
        std::minmax_element(shared.view_mask_ious.begin(), shared.view_mask_ious.end());
    record["fit_iou"] = {{"mean", shared.mask_iou}, {"min", *lo}, {"max", *hi}};
    record["final_fit_loss"] = final_loss;
    record["seconds"] = {{"fit", fit_seconds}, {"total", seconds_since(start)}};
  }
  Json listed = Json::array();
  for (const size_t i : indices) {
    Json entry = {{"id", items[i].id}, {"status", outcomes[i].ok ? "ok" : "skipped"}};
    if (!outcomes[i].ok) entry["reason"] = outcomes[i].reason;
    listed.push_back(entry);
  }
  record["items"] = listed;
  fs::create_directories(asset_record_path(s, fit.asset).parent_path());
  StagedOutput staged;
  {
    const std::string path = asset_record_path(s, fit.asset).string();
    std::ofstream out(staged.stage(path));
    out << record.dump(2) << "\n";
    if (!out) throw file_error(path, "cannot write");
  }
  staged.commit();
  fit.record = record;
  fit.done = true;
}

class ProgressBar {
 public:
  ProgressBar(int total, bool quiet) : total_(total), quiet_(quiet), tty_(::isatty(2) != 0) {}
  void update(int done, int ok, int skipped) {
    if (quiet_) return;
    const bool last = done == total_;
    const auto now = Clock::now();
    if (!last && (!tty_ || now - shown_ < std::chrono::milliseconds(200))) return;
    shown_ = now;
    constexpr int kBar = 30;
    const int filled = total_ > 0 ? kBar * done / total_ : kBar;
    std::fprintf(stderr, "\rpseudogt [%s%s] %d/%d  %d ok  %d skipped%s",
                 std::string(size_t(filled), '#').c_str(),
                 std::string(size_t(kBar - filled), '.').c_str(), done, total_, ok, skipped,
                 last ? "\n" : "");
    std::fflush(stderr);
  }

 private:
  int total_;
  bool quiet_, tty_;
  Clock::time_point shown_{};
};

}  // namespace

int run_pseudogt_command(int argc, char** argv) {
  const Arguments args(argc, argv, 2, kOptions);
  if (args.has("help")) {
    std::cout << kUsage << usage_lines(kOptions);
    return 0;
  }
  if (args.positionals().size() != 1) throw Error(std::string("give one MANIFEST\n") + kUsage);
  const std::string manifest_path = args.positionals()[0];
  Settings s;
  s.output = args.require("output");
  s.resolution = args.get_int("resolution", 512);
  if (s.resolution < 8 || s.resolution > 4096) throw Error("--resolution must be in 8..4096");
  const std::string split = args.get("split").value_or("train");
  if (split != "train" && split != "val" && split != "all") {
    throw Error("--split must be train, val or all, got '" + split + "'");
  }
  const std::string shape_fit = args.get("shape-fit").value_or("per-asset");
  if (shape_fit != "per-asset" && shape_fit != "per-view") {
    throw Error("--shape-fit must be per-asset or per-view, got '" + shape_fit + "'");
  }
  s.shape_fit = shape_fit == "per-asset" ? ShapeFit::per_asset : ShapeFit::per_view;
  s.fit.iterations =
      args.get_int("fit-iterations",
                   s.shape_fit == ShapeFit::per_asset ? kPerAssetIterations : s.fit.iterations);
  s.fit.fit_size = args.get_int("fit-size", s.fit.fit_size);
  s.fit.learning_rate = float(args.get_number("fit-rate").value_or(s.fit.learning_rate));
  if (!(s.fit.learning_rate > 0)) throw Error("--fit-rate must be positive");
  s.fit.smoothness_weight = args.get_number("fit-smoothness").value_or(s.fit.smoothness_weight);
  if (!(s.fit.smoothness_weight >= 0)) throw Error("--fit-smoothness must be ≥ 0");
  if (s.fit.iterations < 0 || s.fit.fit_size < 16) {
    throw Error("--fit-iterations must be ≥ 0 and --fit-size ≥ 16");
  }
  s.fit.views_per_step = args.get_int("fit-views", s.fit.views_per_step);
  if (s.fit.views_per_step < 1) throw Error("--fit-views must be ≥ 1");
  const int seed = args.get_int("seed", int(s.fit.seed));
  if (seed < 0) throw Error("--seed must be ≥ 0");
  s.fit.seed = std::uint64_t(seed);
  s.fit.threads = 1;  // parallel over items or assets instead
  const int rings = args.get_int("template-rings", 16);
  if (rings != 16 && rings != 31) throw Error("--template-rings must be 16 or 31");
  s.template_mesh = make_template_sphere(rings);
  s.compare_visibility = args.has("compare-visibility");
  const bool shape_metrics = args.has("shape-metrics");
  const int threads = std::max(1, args.get_int("threads", omp_get_max_threads()));
  const int sheet_items = std::max(0, args.get_int("sheet-items", 16));

  const std::vector<Item> items = read_dataset(manifest_path, split);
  fs::create_directories(s.output / "items");
  TextureProjectionOptions projection;
  projection.width = projection.height = s.resolution;
  projection.rows =
      TexelRows::corner_aligned;  // the generator's texture as the renderer samples it

  std::vector<Outcome> outcomes(items.size());
  // Rows that are refused before any fit; the rest are work.
  std::vector<size_t> work;
  for (size_t i = 0; i < items.size(); ++i) {
    const Item& item = items[i];
    if (item.dataset_status != "ok") {
      outcomes[i].reason =
          "dataset: " + (item.dataset_reason.empty() ? std::string("status ") + item.dataset_status
                                                     : item.dataset_reason);
    } else if (!usable_id(item.id)) {
      outcomes[i].reason = "id '" + item.id + "' is not a usable folder name";
    } else if (s.shape_fit == ShapeFit::per_asset && !usable_id(item.asset)) {
      outcomes[i].reason = "asset '" + item.asset + "' is not a usable file name";
    } else {
      work.push_back(i);
    }
  }
  // Per asset: its work items, in manifest order; assets in order of first appearance.
  std::vector<AssetFit> asset_fits;
  std::vector<std::vector<size_t>> asset_items;
  if (s.shape_fit == ShapeFit::per_asset) {
    std::map<std::string, size_t> index_of;
    for (const size_t i : work) {
      const auto [at, added] = index_of.emplace(items[i].asset, asset_fits.size());
      if (added) {
        asset_fits.push_back(AssetFit{items[i].asset, false, false, Json()});
        asset_items.emplace_back();
      }
      asset_items[at->second].push_back(i);
    }
  }

  std::vector<Workers> workers(static_cast<size_t>(threads));
  std::mutex progress_mutex;
  ProgressBar progress(int(items.size()), args.has("quiet"));
  int done = 0, ok = 0, skipped = 0;
  auto report_progress = [&](const std::vector<size_t>& finished) {
    std::lock_guard<std::mutex> lock(progress_mutex);
    for (const size_t i : finished) {
      ++done;
      (outcomes[i].ok ? ok : skipped) += 1;
      if (!outcomes[i].ok) {
        std::cerr << "\rskipped " << items[i].id << " (row " << items[i].row
                  << "): " << outcomes[i].reason << "\n";
      }
    }
    progress.update(done, ok, skipped);
  };
  {
    std::vector<size_t> refused;
    for (size_t i = 0; i < items.size(); ++i) {
      if (!outcomes[i].reason.empty()) refused.push_back(i);
    }
    report_progress(refused);
  }
  const auto start = Clock::now();
  if (s.shape_fit == ShapeFit::per_view) {
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (size_t k = 0; k < work.size(); ++k) {
      if (cli_cancellation().requested()) continue;  // no throw out of a parallel loop
      const size_t i = work[k];
      Outcome& o = outcomes[i];
      try {
        if (std::optional<Outcome> finished = finished_outcome(s, items[i])) {
          o = *finished;
        } else {
          o = process_view(s, items[i], thread_workers(s, workers, projection));
        }
      } catch (const std::exception& error) {
        o = Outcome();
        o.reason = error.what();
      }
      report_progress({i});
    }
  } else {
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (size_t a = 0; a < asset_fits.size(); ++a) {
      if (cli_cancellation().requested()) continue;  // no throw out of a parallel loop
      const std::vector<size_t>& indices = asset_items[a];
      try {
        if (!resume_asset(s, items, indices, outcomes, asset_fits[a])) {
          process_asset(s, items, indices, outcomes, asset_fits[a],
                        thread_workers(s, workers, projection));
        }
      } catch (const std::exception& error) {
        for (const size_t i : indices) {
          if (outcomes[i].ok || !outcomes[i].reason.empty()) continue;
          outcomes[i] = Outcome();
          outcomes[i].reason = error.what();
        }
      }
      report_progress(indices);
    }
  }
  cli_cancellation().throw_if_requested();
  const double wall = seconds_since(start);

  // Manifest, report and contact sheet: all or nothing.
  StagedOutput staged;
  {
    std::ofstream out(staged.stage((s.output / "manifest.csv").string()));
    out << csv_line(kManifestHeader);
    for (size_t i = 0; i < items.size(); ++i) {
      const Item& item = items[i];
      const Outcome& o = outcomes[i];
      const std::string f = "items/" + item.id + "/";
      if (o.ok) {
        out << csv_line({item.id, item.asset, item.class_text, f + "texture.png",
                         f + "mesh_map.npy", f + "camera.json", f + "photo.png", f + "mask.png",
                         format_number(o.fit_iou), format_number(o.visible_fraction), "ok", ""});
      } else {
        out << csv_line({item.id, item.asset, item.class_text, "", "", "", "", "", "", "",
                         "skipped", o.reason});
      }
    }
    if (!out) throw file_error((s.output / "manifest.csv").string(), "cannot write");
  }
  Json report_items = Json::array();
  double iou_sum = 0, visible_sum = 0, item_seconds = 0;
  int computed = 0, resumed = 0;
  std::vector<size_t> ok_items;
  for (size_t i = 0; i < items.size(); ++i) {
    const Outcome& o = outcomes[i];
    Json j = {{"id", items[i].id}, {"status", o.ok ? "ok" : "skipped"}};
    if (!o.ok) {
      j["reason"] = o.reason;
    } else {
      j["fit_iou"] = o.fit_iou;
      j["visible_fraction"] = o.visible_fraction;
      j["resumed"] = o.resumed;
      j["seconds"] = {
          {"fit", o.fit_seconds}, {"projection", o.projection_seconds}, {"total", o.total_seconds}};
      if (!o.agreement.is_null()) j["visibility_agreement"] = o.agreement;
      iou_sum += o.fit_iou;
      visible_sum += o.visible_fraction;
      if (o.resumed) {
        ++resumed;
      } else {
        ++computed;
        item_seconds += o.total_seconds;
      }
      ok_items.push_back(i);
    }
    report_items.push_back(j);
  }
  // Items evenly spread over the set, so that the sheet shows many assets.
  std::vector<Image> sheet;
  const size_t sheet_count = std::min(ok_items.size(), size_t(sheet_items));
  for (size_t k = 0; k < sheet_count; ++k) {
    const Item& item = items[ok_items[k * ok_items.size() / sheet_count]];
    sheet.push_back(read_image((item_folder(s, item) / "preview.png").string()));
  }
  Json report = {{"manifest", manifest_path},
                 {"split", split},
                 {"resolution", s.resolution},
                 {"template_rings", rings},
                 {"fit",
                  {{"iterations", s.fit.iterations},
                   {"fit_size", s.fit.fit_size},
                   {"learning_rate", s.fit.learning_rate},
                   {"chamfer_mask_weight", s.fit.chamfer_mask_weight},
                   {"silhouette_weight", s.fit.silhouette_weight},
                   {"smoothness_weight", s.fit.smoothness_weight},
                   {"shape_fit", shape_fit_name(s.shape_fit)},
                   {"views_per_step", s.fit.views_per_step},
                   {"seed", s.fit.seed}}},
                 {"threads", threads},
                 {"summary",
                  {{"items", items.size()},
                   {"ok", ok},
                   {"skipped", skipped},
                   {"resumed", resumed},
                   {"computed", computed},
                   {"mean_fit_iou", ok ? iou_sum / ok : 0.0},
                   {"mean_visible_fraction", ok ? visible_sum / ok : 0.0},
                   {"seconds_per_computed_item", computed ? item_seconds / computed : 0.0},
                   {"wall_seconds", wall},
                   {"items_per_second", computed && wall > 0 ? computed / wall : 0.0}}},
                 {"items", report_items}};
  if (s.shape_fit == ShapeFit::per_asset) {
    Json assets = Json::array();
    for (const AssetFit& fit : asset_fits) {
      Json j = fit.record;
      j["resumed"] = fit.resumed;
      j.erase("items");
      assets.push_back(j);
    }
    report["assets"] = assets;
  }
  if (shape_metrics) {
    std::vector<AssetShapes> assets;
    std::map<std::string, size_t> index_of;
    for (size_t i = 0; i < items.size(); ++i) {
      if (!outcomes[i].ok) continue;
      const auto [at, added] = index_of.emplace(items[i].asset, assets.size());
      if (added) assets.push_back(AssetShapes{items[i].asset, items[i].gt_mesh, {}, {}});
      assets[at->second].mesh_maps.push_back((item_folder(s, items[i]) / "mesh_map.npy").string());
      assets[at->second].textures.push_back((item_folder(s, items[i]) / "texture.png").string());
    }
    const std::vector<AssetShapeMetrics> shapes = compare_asset_shapes(
        s.template_mesh, assets, metrics::SurfaceComparisonOptions(), kShapeCell, threads);
    report["shapes"] = asset_shapes_json(shapes);
    std::vector<Image> rows;
    for (const AssetShapeMetrics& m : shapes) {
      if (!m.error.empty()) std::cerr << "shape metrics of " << m.asset << ": " << m.error << "\n";
      if (m.picture.width > 0) rows.push_back(m.picture);
    }
    // One row per asset: gt_mesh | first item's mesh | last item's mesh, three views each.
    if (!rows.empty()) {
      write_image(staged.stage((s.output / "shapes.png").string()), contact_sheet(rows, 1, 6));
    }
    const Json& mean = report["shapes"]["mean_over_assets"];
    std::cout << "pseudogt shapes: " << mean["assets"].get<int>() << " assets, mean Chamfer-L2 "
              << format_number(mean["chamfer_l2"].get<double>()) << "\n";
  }
  {
    std::ofstream out(staged.stage((s.output / "report.json").string()));
    out << report.dump(2) << "\n";
    if (!out) throw file_error((s.output / "report.json").string(), "cannot write");
  }
  // One row per item: photo | fitted mesh | partial texture.
  if (!sheet.empty()) {
    write_image(staged.stage((s.output / "contact_sheet.png").string()),
                contact_sheet(sheet, 1, 6));
  }
  staged.commit();
  std::cout << "pseudogt: " << ok << " ok (" << resumed << " kept from an earlier run), " << skipped
            << " skipped; mean fit IoU " << format_number(ok ? iou_sum / ok : 0.0) << "; "
            << format_number(wall) << " s\n";
  return 0;
}

}  // namespace meshinv::cli
