// meshinv pseudogt: the pseudo-ground-truth set of a rendered dataset (method-reference §7; format
// in docs/pseudogt.md). Per photo with its mask and camera: fit a symmetric template deformation
// to the mask, project the photo onto the template's UV layout (the generator's full texture
// layout) with Embree visibility, write texture, mesh map, camera, photo and mask. Items run in
// parallel, finished items are kept on a rerun, bad items are skipped with their reason.
#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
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
#include "tools/commands.h"

namespace meshinv::cli {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using Clock = std::chrono::steady_clock;

const std::vector<OptionSpec> kOptions = {
    {"output", true, "output folder of the pseudo-GT set (created; finished items are kept)"},
    {"resolution", true, "texture side in texels (default 512; 128 for small models)"},
    {"split", true, "which dataset split: train (default), val or all"},
    {"fit-iterations", true, "Adam iterations of the mesh fit (default 150)"},
    {"fit-rate", true, "Adam learning rate of the mesh fit (default 0.01)"},
    {"fit-smoothness", true, "weight of the smoothness term of the mesh fit (default 0.005)"},
    {"fit-size", true, "crop size the mesh fit renders at (default 128)"},
    {"template-rings", true, "template sphere: 16 (CUB, default) or 31 (cars) rings"},
    {"threads", true, "items processed in parallel (default: all cores)"},
    {"compare-visibility", false,
     "also compute the reference's gradient visibility (1024² render) and report the agreement"},
    {"sheet-items", true, "items on the contact sheet (default 16)"},
    {"quiet", false, "no progress bar"},
    {"help", false, "show this help"},
};

constexpr char kUsage[] =
    "usage: meshinv pseudogt MANIFEST.csv -o pgt/ [--resolution 512] [--split train]\n"
    "       [--fit-iterations 150] [--threads N] [--compare-visibility]\n";

const std::vector<std::string> kManifestHeader = {
    "id",    "asset", "class",   "texture",          "mesh_map", "camera",
    "photo", "mask",  "fit_iou", "visible_fraction", "status",   "reason"};
constexpr int kSheetCell = 160;  // pixels per contact-sheet picture

struct Item {
  int row = 0;  // in the manifest, 1 = the first after the header
  std::string id, asset, class_text, photo, mask, camera;  // dataset paths resolved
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

// The fitted mesh, shaded grey, as the photo's camera sees it.
Image fitted_mesh_picture(const MeshArrays& mesh, const MatrixX3fR& vertices,
                          const WeakPerspectiveCamera<float>& camera, int size) {
  render::RenderSettings settings;
  settings.width = settings.height = size;
  settings.soft_silhouette = false;
  settings.shading = true;
  settings.threads = 1;
  render::Renderer renderer(settings);
  PlanarMap grey(3, 2, 2);
  grey.values.setConstant(0.6f);
  const render::RenderResult& r = renderer.render(project(camera, vertices), mesh, grey);
  Image picture(size, size, 4);
  for (size_t p = 0; p < r.hard_mask.pixels.size(); ++p) {
    for (int c = 0; c < 3; ++c) picture.pixels[4 * p + c] = 0.5f * r.image.pixels[3 * p + c] + 0.5f;
    picture.pixels[4 * p + 3] = r.hard_mask.pixels[p];
  }
  return picture;
}

struct Workers {
  std::unique_ptr<pseudogt::MeshFitter> fitter;
  std::unique_ptr<TextureProjector> projector;
};

struct Settings {
  fs::path output;
  int resolution = 512;
  bool compare_visibility = false;
  Mesh template_mesh;
  pseudogt::MeshFitOptions fit;
};

fs::path item_folder(const Settings& s, const Item& item) { return s.output / "items" / item.id; }

// A finished item from an earlier run: its item.json (written last) and every file it lists.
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

Outcome process(const Settings& s, const Item& item, Workers& w) {
  const auto start = Clock::now();
  Outcome o;
  const PhotoAndMask pm = read_photo_and_mask(
      item.photo, item.mask.empty() ? std::nullopt : std::optional<std::string>(item.mask));
  const WeakPerspectiveCamera<float> camera = read_camera_json(item.camera);
  if (pm.photo.width != pm.photo.height) {
    throw file_error(item.photo, "is " + std::to_string(pm.photo.width) + "×" +
                                     std::to_string(pm.photo.height) +
                                     ": the mesh fit needs square photos");
  }
  const pseudogt::MeshFit fit = w.fitter->fit(pm.mask, camera);
  o.fit_seconds = seconds_since(start);
  const auto projection_start = Clock::now();
  const ProjectedTexture texture = w.projector->project(fit.vertices, camera, pm.photo, pm.mask);
  o.projection_seconds = seconds_since(projection_start);
  if (texture.filled_texels == 0) throw Error("no texel of the fitted mesh sees the photo");
  o.fit_iou = fit.mask_iou;
  o.visible_fraction = texture.visible_fraction();
  if (s.compare_visibility) {
    const MatrixX3fR ndc = project(camera, fit.vertices);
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
  map.values.assign(fit.mesh_map.values.data(),
                    fit.mesh_map.values.data() + fit.mesh_map.values.size());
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
      sheet_picture(fitted_mesh_picture(w.projector->mesh(), fit.vertices, camera, kSheetCell),
                    kSheetCell),
      sheet_picture(texture.texture, kSheetCell)};
  write_image(staged.stage((folder / "preview.png").string()), contact_sheet(preview, 3, 2));
  o.total_seconds = seconds_since(start);
  o.ok = true;
  Json record = {
      {"id", item.id},
      {"resolution", s.resolution},
      {"fit_iou", o.fit_iou},
      {"visible_fraction", o.visible_fraction},
      {"filled_texels", texture.filled_texels},
      {"visible_texels", texture.visible_texels},
      {"covered_texels", texture.covered_texels},
      {"final_fit_loss", fit.losses.empty() ? 0.0 : fit.losses.back()},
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
  s.fit.iterations = args.get_int("fit-iterations", s.fit.iterations);
  s.fit.fit_size = args.get_int("fit-size", s.fit.fit_size);
  s.fit.learning_rate = float(args.get_number("fit-rate").value_or(s.fit.learning_rate));
  if (!(s.fit.learning_rate > 0)) throw Error("--fit-rate must be positive");
  s.fit.smoothness_weight = args.get_number("fit-smoothness").value_or(s.fit.smoothness_weight);
  if (!(s.fit.smoothness_weight >= 0)) throw Error("--fit-smoothness must be ≥ 0");
  if (s.fit.iterations < 0 || s.fit.fit_size < 16) {
    throw Error("--fit-iterations must be ≥ 0 and --fit-size ≥ 16");
  }
  s.fit.threads = 1;  // parallel over items instead
  const int rings = args.get_int("template-rings", 16);
  if (rings != 16 && rings != 31) throw Error("--template-rings must be 16 or 31");
  s.template_mesh = make_template_sphere(rings);
  s.compare_visibility = args.has("compare-visibility");
  const int threads = std::max(1, args.get_int("threads", omp_get_max_threads()));
  const int sheet_items = std::max(0, args.get_int("sheet-items", 16));

  const std::vector<Item> items = read_dataset(manifest_path, split);
  fs::create_directories(s.output / "items");
  TextureProjectionOptions projection;
  projection.width = projection.height = s.resolution;
  projection.rows =
      TexelRows::corner_aligned;  // the generator's texture as the renderer samples it

  std::vector<Outcome> outcomes(items.size());
  std::vector<Workers> workers(static_cast<size_t>(threads));
  std::mutex progress_mutex;
  ProgressBar progress(int(items.size()), args.has("quiet"));
  int done = 0, ok = 0, skipped = 0;
  const auto start = Clock::now();
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (size_t i = 0; i < items.size(); ++i) {
    const Item& item = items[i];
    Outcome& o = outcomes[i];
    try {
      if (item.dataset_status != "ok") {
        o.reason = "dataset: " + (item.dataset_reason.empty()
                                      ? std::string("status ") + item.dataset_status
                                      : item.dataset_reason);
      } else if (!usable_id(item.id)) {
        o.reason = "id '" + item.id + "' is not a usable folder name";
      } else if (std::optional<Outcome> finished = finished_outcome(s, item)) {
        o = *finished;
      } else {
        Workers& w = workers[size_t(omp_get_thread_num())];
        if (!w.fitter) {
          w.fitter = std::make_unique<pseudogt::MeshFitter>(s.template_mesh, s.fit);
          w.projector = std::make_unique<TextureProjector>(s.template_mesh, projection);
        }
        o = process(s, item, w);
      }
    } catch (const std::exception& error) {
      o = Outcome();
      o.reason = error.what();
    }
    std::lock_guard<std::mutex> lock(progress_mutex);
    ++done;
    (o.ok ? ok : skipped) += 1;
    if (!o.ok)
      std::cerr << "\rskipped " << item.id << " (row " << item.row << "): " << o.reason << "\n";
    progress.update(done, ok, skipped);
  }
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
  std::vector<Image> sheet;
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
      if (int(sheet.size()) < sheet_items) {
        sheet.push_back(read_image((item_folder(s, items[i]) / "preview.png").string()));
      }
    }
    report_items.push_back(j);
  }
  const Json report = {{"manifest", manifest_path},
                       {"split", split},
                       {"resolution", s.resolution},
                       {"template_rings", rings},
                       {"fit",
                        {{"iterations", s.fit.iterations},
                         {"fit_size", s.fit.fit_size},
                         {"learning_rate", s.fit.learning_rate},
                         {"chamfer_mask_weight", s.fit.chamfer_mask_weight},
                         {"silhouette_weight", s.fit.silhouette_weight},
                         {"smoothness_weight", s.fit.smoothness_weight}}},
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
