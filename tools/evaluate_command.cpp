// meshinv evaluate: reconstructions of a dataset split scored against the dataset's ground truth
// (mask IoUs, surface Chamfer / F-score, voxel 3D IoU, novel views; docs/evaluation.md), resumable
// item by item, with the GAN prior or (--no-prior) the baseline that fits the maps directly;
// `meshinv evaluate sensitivity`: the Appendix C study of the mask losses against the 3D error;
// `meshinv evaluate compare A/ B/`: two finished evaluations side by side.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <tuple>

#include "core/dataset/dataset_manifest.h"
#include "core/inversion/direct_fit.h"
#include "core/inversion/inverter.h"
#include "core/evaluation/evaluation_comparison.h"
#include "core/evaluation/evaluation_report.h"
#include "core/evaluation/fid_protocol.h"
#include "core/evaluation/inception_features.h"
#include "core/evaluation/latent_sensitivity.h"
#include "core/evaluation/log_log_plot.h"
#include "core/evaluation/reconstruction_metrics.h"
#include "core/prior/generator_file.h"
#include "core/reconstruction/default_model.h"
#include "core/reconstruction/file_hash.h"
#include "core/reconstruction/reconstruction_files.h"
#include "core/reconstruction/reconstruction_method.h"
#include "geometry/atomic_output.h"
#include "geometry/camera_json.h"
#include "geometry/contact_sheet.h"
#include "geometry/error.h"
#include "geometry/mesh_io.h"
#include "geometry/npy.h"
#include "geometry/texture_image.h"
#include "tools/arguments.h"
#include "tools/commands.h"
#include "tools/inversion_arguments.h"
#include "tools/progress_bar.h"
#include "tools/shard.h"

namespace meshinv::cli {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

const std::vector<OptionSpec> kOptions = {
    {"model", true, "generator model (default: the bundled prior, as reconstruct)"},
    {"no-prior", false,
     "the no-prior baseline instead of the GAN inversion: fit the mesh map and texture directly "
     "(no model; docs/reconstruction.md)"},
    {"rings", true, "with --no-prior: template rings, 31 (cars, default) or 16 (CUB)"},
    {"texture-start", true, "with --no-prior: the start texture, photo-mean (default) or grey"},
    {"texture-size", true,
     "side of the written texture in pixels (default: the model's); with --no-prior the side of "
     "the fitted texture, a multiple of 4 (default 128)"},
    {"output", true, "output folder (items/<id>/, report.json, report.md, grid.png)"},
    {"split", true, "manifest rows to evaluate: val (default), train or all"},
    {"limit", true, "only the first N rows of the split (before sharding)"},
    {"shard", true, "run only rows k with k mod N = i (i/N); the report covers all done rows"},
    {"camera", true,
     "given (default: the dataset camera starts the inversion) or estimate (from the mask)"},
    {"surface-samples", true, "points per surface for Chamfer / F-score (default 10000)"},
    {"thresholds", true, "F-score thresholds, comma-separated (default 0.01,0.02,0.05)"},
    {"voxels", true, "N of the N³ grid of the 3D IoU (default 64)"},
    {"grid", true, "items in grid.png (default 8)"},
    {"inception", true,
     "Inception-v3 weights (tools/convert_inception.py of torchvision's inception_v3): adds "
     "FID_1, FID_10 and FID_12 (default: FID skipped)"},
    {"inception-size", true,
     "side the FID pictures are resized to for Inception (default 299, the reference's; smaller "
     "is faster but not comparable to published FIDs)"},
    {"quiet", false, "no progress output"},
    {"help", false, "show this help"},
};
constexpr char kUsage[] =
    "usage: meshinv evaluate MANIFEST --model M -o eval/ [--split val] [--limit N] [--shard i/N]\n"
    "       [--camera given|estimate] [--threads T] [...]\n"
    "       meshinv evaluate MANIFEST --no-prior [--rings 31|16] [--texture-size 128] [...] -o "
    "eval_np/\n"
    "       meshinv evaluate sensitivity --model M -o dir/ [--samples 100] [...]\n"
    "       meshinv evaluate compare A/ B/ [-o comparison.md]\n";

const std::vector<OptionSpec> kCompareOptions = {
    {"output", true, "the markdown file to write (default: print it)"},
    {"help", false, "show this help"},
};

const std::vector<OptionSpec> kSensitivityOptions = {
    {"model", true, "generator model (default: the bundled prior)"},
    {"output", true, "output folder (sensitivity.json, .md, .png, .svg)"},
    {"samples", true, "latent codes (default 100, as Appendix C)"},
    {"etas", true, "jitter sizes, comma-separated (default 11 log-spaced in [1e-6, 1e-1])"},
    {"seed", true, "seed of the codes, directions and surface samples (default 0)"},
    {"truncation", true, "truncate the codes at σ (default: none)"},
    {"size", true, "render side in pixels (default 256)"},
    {"surface-samples", true, "points per mesh for the 3D Chamfer (default 4000)"},
    {"threads", true, "threads (default: all)"},
    {"quiet", false, "no progress output"},
    {"help", false, "show this help"},
};

// The turntable views (of 12: 0°, 120°, 240°) shown in grid.png, and the number of its items.
constexpr int kGridViews[] = {0, 4, 8};
constexpr int kDefaultGridItems = 8;
constexpr char kFidSkippedNote[] =
    "FID skipped: no --inception weights given (convert torchvision's inception_v3 state dict "
    "with tools/convert_inception.py; docs/evaluation.md)";
// Per item: the Inception features of its FID pictures (core/evaluation/fid_protocol.h).
constexpr char kFeaturesFile[] = "inception_features.npy";

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::vector<double> parse_numbers(const std::string& option, const std::string& text) {
  std::vector<double> values;
  std::stringstream cells(text);
  for (std::string cell; std::getline(cells, cell, ',');) {
    size_t used = 0;
    double v = 0;
    try {
      v = std::stod(cell, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != cell.size() || !std::isfinite(v) || v <= 0) {
      throw Error("option --" + option + " expects positive numbers separated by commas, got '" +
                  text + "'");
    }
    values.push_back(v);
  }
  if (values.empty()) throw Error("option --" + option + " is empty");
  return values;
}

// The FID feature extractor of a run with --inception, and its weights' identity.
struct FidNetwork {
  std::string path, hash;
  evaluation::InceptionFeatures network;

  // What an item's features must match to enter this run's FID.
  Json identity() const { return {{"weights_hash", hash}, {"input_size", network.input_size()}}; }
};

struct Settings {
  inversion::InversionOptions inversion;
  bool dataset_camera = true;
  evaluation::ReconstructionMetricsOptions metrics;
  reconstruction::ReconstructionOutputOptions output;
  std::optional<FidNetwork> fid;
};

void write_features(const std::string& path, const Eigen::MatrixXf& features) {
  NpyArray<float> a;
  a.shape = {size_t(features.rows()), size_t(features.cols())};
  a.values.reserve(size_t(features.size()));
  for (Eigen::Index r = 0; r < features.rows(); ++r) {
    for (Eigen::Index c = 0; c < features.cols(); ++c) a.values.push_back(features(r, c));
  }
  write_npy(path, a);
}

Eigen::MatrixXf read_features(const std::string& path) {
  const NpyArray<float> a = read_npy_float32(path);
  if (a.shape.size() != 2 || a.shape[0] != size_t(evaluation::kFidRowsPerItem) ||
      a.shape[1] != size_t(evaluation::kInceptionFeatureSize)) {
    throw file_error(path, "is not a " + std::to_string(evaluation::kFidRowsPerItem) + " × " +
                               std::to_string(evaluation::kInceptionFeatureSize) + " feature matrix");
  }
  Eigen::MatrixXf m(evaluation::kFidRowsPerItem, evaluation::kInceptionFeatureSize);
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) m(r, c) = a.values[size_t(r * m.cols() + c)];
  }
  return m;
}

// One manifest row's inputs, read and checked before the long inversion.
struct ItemInput {
  PhotoAndMask photo;
  evaluation::GroundTruth truth;
};

ItemInput read_item(const fs::path& root, const dataset::DatasetRow& row) {
  if (row.gt_mesh.empty()) throw Error("the row has no gt_mesh");
  ItemInput input;
  input.photo = read_photo_and_mask((root / row.photo).string(), (root / row.mask).string());
  input.truth.camera = read_camera_json((root / row.camera).string());
  const std::string mesh_path = (root / row.gt_mesh).string();
  MeshFile file = read_mesh(mesh_path);
  if (!file.has_wedge_uvs) throw file_error(mesh_path, "has no texture coordinates");
  if (file.texture_file.empty()) throw file_error(mesh_path, "names no texture");
  const Image texture =
      read_image((fs::path(mesh_path).parent_path() / file.texture_file).string());
  input.truth.mesh = extract_mesh_arrays(file.mesh);
  input.truth.texture = texture_from_image(texture);
  input.truth.mask = input.photo.mask;
  return input;
}

// Inverts the row's photo, writes the reconstruction and the metric files into `folder`
// (item.json last: it marks the item done) and returns the item's record.
Json evaluate_item(reconstruction::ReconstructionMethod& method, const MeshArrays& template_arrays,
                   const dataset::DatasetRow& row, const fs::path& root, const fs::path& folder,
                   Settings& settings, const reconstruction::ModelIdentity& model) {
  const auto start = Clock::now();
  const ItemInput input = read_item(root, row);
  const inversion::InversionOptions& options = method.options();
  std::optional<std::int64_t> class_index;
  if (method.kind() == inversion::InversionMethod::gan_inversion && model.config.class_count > 0) {
    if (row.class_index < 0 || row.class_index >= model.config.class_count) {
      throw Error("class " + std::to_string(row.class_index) + " is outside the model's [0, " +
                  std::to_string(model.config.class_count) + ")");
    }
    class_index = row.class_index;
  }
  std::optional<WeakPerspectiveCamera<float>> camera;
  inversion::PreparedPhoto prepared;
  try {
    prepared = inversion::prepare_photo(input.photo.photo, input.photo.mask, options.image_size);
    if (settings.dataset_camera) camera = inversion::camera_in_crop(input.truth.camera, prepared);
  } catch (const Error& error) {
    throw file_error((root / row.mask).string(), error.what());
  }
  const double read_seconds = seconds_since(start);

  reconstruction::StagingFolder staging(folder);
  const inversion::InversionResult result = method.run(prepared, class_index, camera);
  auto stage_start = Clock::now();
  reconstruction::write_reconstruction(staging, method.template_mesh(), result, options,
                                       (root / row.photo).string(), model, settings.output,
                                       method.direct_options());
  staging.commit();
  const double write_seconds = seconds_since(stage_start);

  const evaluation::ReconstructionMetrics scores = evaluation::evaluate_reconstruction(
      result, template_arrays, options.quaternion_mode, input.truth, settings.metrics);
  std::vector<Image> views = scores.views.reconstruction_pictures;
  views.insert(views.end(), scores.views.reference_pictures.begin(),
               scores.views.reference_pictures.end());
  std::vector<Image> grid_row = {result.input.image, read_image((folder / "overlay.png").string())};
  for (const int v : kGridViews)
    grid_row.push_back(scores.views.reconstruction_pictures[size_t(v)]);
  for (const int v : kGridViews) grid_row.push_back(scores.views.reference_pictures[size_t(v)]);
  StagedOutput pictures;
  write_image(pictures.stage((folder / "novel_views.png").string()),
              contact_sheet(views, int(scores.views.reconstruction_pictures.size())));
  write_image(pictures.stage((folder / "grid_row.png").string()), contact_sheet(grid_row, 8));
  double inception_seconds = 0;
  Json inception;
  if (settings.fid) {
    stage_start = Clock::now();
    const Eigen::MatrixXf features =
        settings.fid->network.features(evaluation::fid_pictures(result, scores.views));
    write_features(pictures.stage((folder / kFeaturesFile).string()), features);
    inception = settings.fid->identity();
    inception["features"] = kFeaturesFile;
    inception_seconds = seconds_since(stage_start);
  }
  pictures.commit();

  Json record;
  record["method"] = inversion::inversion_method_name(method.kind());
  record["id"] = row.id;
  record["asset"] = row.asset;
  record["split"] = row.split;
  record["class"] = row.class_index;
  record["photo"] = row.photo;
  record["camera_source"] = settings.dataset_camera ? "dataset" : "estimated";
  record["metrics"] = evaluation::metrics_json(scores);
  if (!inception.is_null()) record["inception"] = inception;
  record["warnings"] = result.warnings;
  const evaluation::MetricTimings& t = scores.seconds;
  record["seconds"] = {{"read", read_seconds},
                       {"prepare", result.timings.prepare},
                       {"camera", result.timings.camera},
                       {"initialisation", result.timings.initialisation},
                       {"optimisation", result.timings.optimisation},
                       {"write", write_seconds},
                       {"mask_metrics", t.mask},
                       {"surface_metrics", t.surface},
                       {"voxel_iou", t.voxels},
                       {"novel_views", t.views},
                       {"inception_features", inception_seconds},
                       {"total", seconds_since(start)}};
  StagedOutput done;
  std::ofstream((done.stage((folder / "item.json").string()))) << record.dump(2) << "\n";
  done.commit();
  return record;
}

Json read_record(const fs::path& path) {
  std::ifstream in(path);
  Json record = Json::parse(in, nullptr, false);
  if (record.is_discarded() || !record.is_object()) {
    throw file_error(path.string(), "is not valid JSON");
  }
  return record;
}

// The method an item.json was written by (items from before the no-prior variant were all the
// GAN inversion's).
std::string record_method(const Json& record) {
  return record.value("method",
                      inversion::inversion_method_name(inversion::InversionMethod::gan_inversion));
}

// One output folder holds one method's items: resuming with the other method would mix the two
// in one report. Throws meshinv::Error naming the first item.json of another method.
void check_one_method(const fs::path& items_folder, const std::string& method) {
  if (!fs::is_directory(items_folder)) return;
  std::vector<fs::path> records;
  for (const fs::directory_entry& entry : fs::directory_iterator(items_folder)) {
    if (fs::exists(entry.path() / "item.json")) records.push_back(entry.path() / "item.json");
  }
  std::sort(records.begin(), records.end());
  for (const fs::path& path : records) {
    const std::string found = record_method(read_record(path));
    if (found != method) {
      throw file_error(path.string(), "was written by method " + found + ", this run is " + method +
                                          ": one output folder holds one method's "
                                          "items (give another -o)");
    }
  }
}

// The report's "fid" section: FID_1/10/12 (fid_protocol.h) over the done items whose features
// come from these weights, or why there is none.
Json fid_report(const FidNetwork* fid, const std::vector<Json>& records,
                const fs::path& items_folder) {
  if (!fid) return {{"computed", false}, {"note", kFidSkippedNote}};
  std::vector<Eigen::MatrixXf> features;
  int other_weights = 0;
  for (const Json& record : records) {
    const Json* inception = record.contains("inception") ? &record["inception"] : nullptr;
    if (!inception || inception->value("weights_hash", "") != fid->hash ||
        inception->value("input_size", 0) != fid->network.input_size()) {
      ++other_weights;
      continue;
    }
    const std::string id = record.value("id", "");
    features.push_back(read_features((items_folder / id / kFeaturesFile).string()));
  }
  Json report = {
      {"weights",
       {{"path", fid->path}, {"hash", fid->hash}, {"input_size", fid->network.input_size()}}},
      {"items", features.size()},
      {"items_without_features", other_weights}};
  if (features.size() < 2) {
    report["computed"] = false;
    report["note"] = "FID skipped: " + std::to_string(features.size()) +
                     " item(s) with features of these weights and input size, at least 2 needed "
                     "(items done without --inception or with other weights have none)";
    return report;
  }
  const evaluation::FidScores s = evaluation::fid_scores(features);
  report["computed"] = true;
  report["fid_1"] = s.fid_1;
  report["fid_10"] = s.fid_10;
  report["fid_12"] = s.fid_12;
  report["fid_10_reference_filter"] = s.fid_10_reference_filter;
  report["note"] =
      "FID_1: predictions vs inputs (black background); FID_12: the reconstructions' 12 views vs "
      "the assets' 12 views (white background); FID_10: without 90° and 270°; "
      "fid_10_reference_filter: the reference's filter, which drops only 270° (11 views). " +
      std::to_string(features.size()) + " items: " + std::to_string(features.size()) +
      " samples per FID_1 set, 12 per item for FID_12; FID is biased upwards at so few "
      "samples, so compare runs over the same items only.";
  return report;
}

std::string fid_summary_line(const Json& fid) {
  if (!fid.value("computed", false)) return fid.value("note", "FID skipped");
  std::ostringstream line;
  line << "FID_1 " << fid["fid_1"].get<double>() << ", FID_10 " << fid["fid_10"].get<double>()
       << ", FID_12 " << fid["fid_12"].get<double>() << " over " << fid["items"].get<int>()
       << " items";
  return line.str();
}

int run_evaluation(const Arguments& args) {
  if (args.positionals().size() != 1) throw Error(std::string("give one MANIFEST\n") + kUsage);
  const std::string manifest_path = args.positionals()[0];
  const fs::path root = fs::path(manifest_path).parent_path();
  const fs::path output(args.require("output"));
  const std::string split = args.get("split").value_or("val");
  if (split != "val" && split != "train" && split != "all") {
    throw Error("option --split must be val, train or all, got '" + split + "'");
  }
  const int limit = args.get_int("limit", 0);
  if (limit < 0) throw Error("option --limit must be ≥ 0");
  int shard = 0, shards = 1;
  if (args.has("shard")) std::tie(shard, shards) = parse_shard(*args.get("shard"));

  const bool no_prior = args.has("no-prior");
  for (const char* option : {"model", "init-samples", "init-finalists", "raw-quaternion"}) {
    if (no_prior && args.has(option)) {
      throw Error(std::string("--") + option + " does not apply to --no-prior (there is no model)");
    }
  }
  refuse_ablations_with_no_prior(args, no_prior);
  for (const char* option : {"rings", "texture-start"}) {
    if (!no_prior && args.has(option)) {
      throw Error(std::string("--") + option + " goes with --no-prior");
    }
  }
  Settings settings;
  const std::string camera_mode = args.get("camera").value_or("given");
  if (camera_mode != "given" && camera_mode != "estimate") {
    throw Error("option --camera must be given or estimate, got '" + camera_mode + "'");
  }
  settings.dataset_camera = camera_mode == "given";
  inversion::InversionOptions& options = settings.inversion;
  options = read_inversion_options(
      args, no_prior ? inversion::direct_fit_inversion_options() : inversion::InversionOptions());
  inversion::DirectFitOptions direct;
  if (no_prior) {
    direct.template_rings = args.get_int("rings", inversion::kDirectTemplateRings);
    direct.texture_resolution = args.get_int("texture-size", inversion::kDirectTextureResolution);
    if (args.has("texture-start")) {
      direct.texture_start = inversion::parse_texture_start(*args.get("texture-start"));
    }
    inversion::validate(direct, options.iterations.size());
  } else {
    settings.output.texture_size = args.get_int("texture-size", 0);
    reconstruction::validate(settings.output);
  }
  settings.metrics.surface.samples =
      args.get_int("surface-samples", metrics::kDefaultSurfaceSamples);
  if (settings.metrics.surface.samples < 1) throw Error("option --surface-samples must be ≥ 1");
  settings.metrics.surface.seed = options.seed;
  if (args.has("thresholds")) {
    settings.metrics.surface.thresholds = parse_numbers("thresholds", *args.get("thresholds"));
  }
  settings.metrics.voxel_resolution = args.get_int("voxels", metrics::kDefaultVoxelResolution);
  if (settings.metrics.voxel_resolution < 2 || settings.metrics.voxel_resolution > 1024) {
    throw Error("option --voxels must be in [2, 1024]");
  }
  settings.metrics.views.threads = options.threads;
  if (const auto weights = args.get("inception")) {
    const int size = args.get_int("inception-size", evaluation::kInceptionInputSize);
    settings.fid.emplace(FidNetwork{*weights, reconstruction::file_hash(*weights),
                                    evaluation::InceptionFeatures(*weights, size)});
  } else if (args.has("inception-size")) {
    throw Error("--inception-size goes with --inception");
  }
  const int grid_items = args.get_int("grid", kDefaultGridItems);
  if (grid_items < 0) throw Error("option --grid must be ≥ 0");

  // Rows of the split (and the limit) in manifest order; this shard's share of them.
  const std::vector<dataset::DatasetRow> all_rows = dataset::read_dataset_manifest(manifest_path);
  std::vector<dataset::DatasetRow> rows;
  for (const dataset::DatasetRow& row : all_rows) {
    if (split == "all" || row.split == split) rows.push_back(row);
    if (limit > 0 && int(rows.size()) == limit) break;
  }
  const std::string method_name = inversion::inversion_method_name(
      no_prior ? inversion::InversionMethod::no_prior : inversion::InversionMethod::gan_inversion);
  const fs::path items_folder = output / "items";
  check_one_method(items_folder, method_name);
  std::optional<std::string> model_path;
  if (!no_prior) {
    model_path = args.has("model") ? *args.get("model") : reconstruction::default_model_path();
  }
  reconstruction::ReconstructionMethod method(model_path, options, direct);
  const reconstruction::ModelIdentity& model = method.model();
  const MeshArrays template_arrays = extract_mesh_arrays(method.template_mesh());
  fs::create_directories(items_folder);

  std::map<std::string, std::string> failures;
  std::vector<size_t> todo;
  for (size_t k = size_t(shard); k < rows.size(); k += size_t(shards)) {
    if (rows[k].status == "ok" && !fs::exists(items_folder / rows[k].id / "item.json")) {
      todo.push_back(k);
    }
  }
  const bool quiet = args.has("quiet");
  ProgressBar bar("evaluate", int(todo.size()), quiet);
  const auto start = Clock::now();
  int evaluated = 0;
  for (const size_t k : todo) {
    const dataset::DatasetRow& row = rows[k];
    try {
      const Json record =
          evaluate_item(method, template_arrays, row, root, items_folder / row.id, settings, model);
      ++evaluated;
      std::ostringstream note;
      note << row.id << ": IoU " << record["metrics"]["mask_iou_input"].get<double>()
           << ", Chamfer " << record["metrics"]["chamfer_l2"].get<double>();
      bar.update(evaluated + int(failures.size()), note.str());
    } catch (const Error& error) {
      failures[row.id] = error.what();
      std::cerr << "meshinv evaluate: skipped " << row.id << ": " << error.what() << "\n";
      bar.update(evaluated + int(failures.size()));
    }
  }

  // The report covers every done row of the selection, from this run, earlier runs or shards.
  std::vector<Json> records;
  std::vector<evaluation::SkippedItem> skipped;
  std::vector<Image> grid;
  int pending = 0;
  for (const dataset::DatasetRow& row : rows) {
    const fs::path folder = items_folder / row.id;
    if (row.status != "ok") {
      skipped.push_back({row.id, row.reason.empty() ? "skipped in the manifest" : row.reason});
    } else if (fs::exists(folder / "item.json")) {
      records.push_back(read_record(folder / "item.json"));
      if (int(grid.size()) < grid_items && fs::exists(folder / "grid_row.png")) {
        grid.push_back(read_image((folder / "grid_row.png").string()));
      }
    } else if (failures.count(row.id) > 0) {
      skipped.push_back({row.id, failures[row.id]});
    } else {
      ++pending;
    }
  }
  Json header;
  header["method"] = method_name;
  header["manifest"] = manifest_path;
  header["model"] = no_prior ? Json() : Json{{"path", model.path}, {"hash", model.hash}};
  header["fid"] = fid_report(settings.fid ? &*settings.fid : nullptr, records, items_folder);
  header["options"] = {
      {"split", split}, {"limit", limit}, {"camera", camera_mode}, {"seed", options.seed}};
  if (!no_prior) {
    header["options"]["init_samples"] = options.init_samples;
    header["options"]["init_finalists"] = options.init_finalists;
  }
  header["options"]["iterations"] = options.iterations;
  header["options"]["smoothness_weight"] =
      options.losses.smoothness.enabled ? options.losses.smoothness.weight : 0.0;
  // Which mask and texture terms the run optimised (the ablations of docs/results.md), as
  // weights, 0 when off; each item's report.json has the full term list.
  const auto weight_of = [](const loss::LossTerm& term) {
    return term.enabled ? term.weight : 0.0;
  };
  const loss::LossOptions& l = options.losses;
  header["options"]["loss_weights"] = {
      {"chamfer_mask", weight_of(l.chamfer_mask)},
      {"iou_mask", weight_of(l.iou_mask)},
      {"l1_mask", weight_of(l.l1_mask)},
      {"chamfer_texture_pixel", weight_of(l.chamfer_texture_pixel)},
      {"l1_texture", weight_of(l.l1_texture)}};
  header["options"]["spatial_threshold"] = l.chamfer_texture.spatial_threshold;
  header["options"]["fine_tune_camera"] = options.fine_tune_camera;
  header["options"]["surface_samples"] = settings.metrics.surface.samples;
  header["options"]["thresholds"] = settings.metrics.surface.thresholds;
  header["options"]["voxels"] = settings.metrics.voxel_resolution;
  if (no_prior) {
    header["no_prior"] = {{"texture_resolution", direct.texture_resolution},
                          {"template_rings", direct.template_rings},
                          {"texture_start", inversion::texture_start_name(direct.texture_start)},
                          {"shape_learning_rates", direct.shape_learning_rates},
                          {"texture_learning_rates", direct.texture_learning_rates}};
  }
  header["rows"] = rows.size();
  header["pending"] = pending;
  header["this_run"] = {{"shard", std::to_string(shard) + "/" + std::to_string(shards)},
                        {"evaluated", evaluated},
                        {"failed", failures.size()},
                        {"seconds", seconds_since(start)}};
  const Json report = evaluation::evaluation_report_json(header, records, skipped);
  StagedOutput files;
  std::ofstream(files.stage((output / "report.json").string())) << report.dump(2) << "\n";
  std::ofstream(files.stage((output / "report.md").string()))
      << evaluation::evaluation_report_markdown(report);
  if (!grid.empty())
    write_image(files.stage((output / "grid.png").string()), contact_sheet(grid, 1));
  files.commit();
  if (!quiet) {
    std::cout << "evaluated " << evaluated << " items (" << records.size() << " done in all, "
              << skipped.size() << " skipped, " << pending << " pending); "
              << fid_summary_line(header["fid"]) << "\n"
              << "wrote " << (output / "report.md").string() << "\n";
  }
  return records.empty() && !rows.empty() ? 1 : 0;
}

int run_sensitivity(const Arguments& args) {
  const fs::path output(args.require("output"));
  evaluation::SensitivityOptions options;
  options.samples = args.get_int("samples", options.samples);
  if (options.samples < 1) throw Error("option --samples must be ≥ 1");
  if (args.has("etas")) options.etas = parse_numbers("etas", *args.get("etas"));
  if (args.has("seed")) options.seed = std::uint64_t(args.get_int("seed", 0));
  if (const auto sigma = args.get_number("truncation")) options.truncation = float(*sigma);
  options.size = args.get_int("size", options.size);
  if (options.size < 16) throw Error("option --size must be ≥ 16");
  options.surface_samples = args.get_int("surface-samples", options.surface_samples);
  if (options.surface_samples < 1) throw Error("option --surface-samples must be ≥ 1");
  options.threads = args.get_int("threads", 0);
  const std::string model_path =
      args.has("model") ? *args.get("model") : reconstruction::default_model_path();
  auto generator = prior::load_generator(model_path);
  ProgressBar bar("sensitivity", options.samples, args.has("quiet"));
  const evaluation::SensitivityStudy study =
      evaluation::run_sensitivity_study(*generator, options, [&](int done, int) { bar.update(done); });

  Json json;
  json["model"] = {{"path", model_path}, {"hash", reconstruction::file_hash(model_path)}};
  json["options"] = {{"samples", options.samples},
                     {"etas", study.etas},
                     {"seed", options.seed},
                     {"size", options.size},
                     {"surface_samples", options.surface_samples}};
  Json fits = Json::array();
  for (const evaluation::LossFit& f : study.fits) {
    fits.push_back({{"loss", f.loss},
                    {"slope", f.slope},
                    {"intercept", f.intercept},
                    {"r_squared", f.r_squared},
                    {"points", f.points},
                    {"dropped", f.dropped}});
  }
  json["fits"] = fits;
  json["seconds"] = study.seconds;
  Json points = Json::array();
  for (const evaluation::SensitivityPoint& p : study.points) {
    points.push_back({p.sample, p.eta, p.chamfer_3d, p.chamfer_mask, p.soft_iou, p.soft_l1,
                      p.hard_iou, p.hard_l1});
  }
  json["points_columns"] = {"sample",   "eta",     "chamfer_3d", "chamfer_mask",
                            "soft_iou", "soft_l1", "hard_iou",   "hard_l1"};
  json["points"] = points;

  // Titles and colours in kSensitivityLosses order.
  const std::vector<std::pair<std::string, std::string>> names = {{"Chamfer mask", "#1f77b4"},
                                                                  {"1 - soft IoU", "#d62728"},
                                                                  {"soft L1", "#2ca02c"},
                                                                  {"1 - hard IoU", "#9467bd"},
                                                                  {"hard L1", "#ff7f0e"}};
  std::vector<evaluation::ScatterSeries> series;
  for (size_t l = 0; l < names.size(); ++l) {
    evaluation::ScatterSeries s{names[l].first, names[l].second, {}, std::nullopt};
    for (const evaluation::SensitivityPoint& p : study.points) {
      s.points.emplace_back(p.chamfer_3d, evaluation::sensitivity_loss(p, l));
    }
    if (study.fits[l].points >= 2) s.line = {study.fits[l].slope, study.fits[l].intercept};
    series.push_back(s);
  }
  std::ostringstream md;
  md << "# Sensitivity of the mask losses to the 3D error (Appendix C)\n\n"
     << "Model `" << model_path << "`, " << options.samples << " codes, " << study.etas.size()
     << " jitter sizes η in [" << study.etas.front() << ", " << study.etas.back() << "], "
     << study.seconds << " s.\n\n"
     << "| loss | slope of log abs(ΔL) vs log Chamfer-3D | R² | points | dropped (ΔL = 0) |\n"
     << "|---|---|---|---|---|\n";
  for (size_t l = 0; l < names.size(); ++l) {
    const evaluation::LossFit& f = study.fits[l];
    md << "| " << names[l].first << " | " << f.slope << " | " << f.r_squared << " | " << f.points
       << " | " << f.dropped << " |\n";
  }
  fs::create_directories(output);
  StagedOutput files;
  std::ofstream(files.stage((output / "sensitivity.json").string())) << json.dump(1) << "\n";
  std::ofstream(files.stage((output / "sensitivity.md").string())) << md.str();
  std::ofstream(files.stage((output / "sensitivity.svg").string()))
      << evaluation::log_log_panels_svg(series, "3D Chamfer-L2 (jittered vs original)");
  write_image(files.stage((output / "sensitivity.png").string()),
              evaluation::log_log_panels_image(series));
  files.commit();
  if (!args.has("quiet")) std::cout << md.str();
  return 0;
}

// Two finished evaluation folders (their report.json) side by side, as markdown.
int run_compare(const Arguments& args) {
  if (args.positionals().size() != 2) {
    throw Error(std::string("give two evaluation folders A/ B/\n") + kUsage);
  }
  std::vector<evaluation::LabelledReport> reports;
  for (const std::string& folder : args.positionals()) {
    const fs::path path = fs::path(folder) / "report.json";
    if (!fs::exists(path)) throw file_error(path.string(), "does not exist (not an evaluation?)");
    reports.push_back({folder, read_record(path)});
  }
  const std::string md = evaluation::evaluation_comparison_markdown(reports[0], reports[1]);
  if (const auto output = args.get("output")) {
    StagedOutput file;
    std::ofstream(file.stage(*output)) << md;
    file.commit();
  } else {
    std::cout << md;
  }
  return 0;
}

}  // namespace

int run_evaluate_command(int argc, char** argv) {
  if (argc >= 3 && std::string(argv[2]) == "compare") {
    const Arguments args(argc, argv, 3, kCompareOptions);
    if (args.has("help")) {
      std::cout << kUsage << usage_lines(kCompareOptions);
      return 0;
    }
    return run_compare(args);
  }
  if (argc >= 3 && std::string(argv[2]) == "sensitivity") {
    const Arguments args(argc, argv, 3, kSensitivityOptions);
    if (args.has("help")) {
      std::cout << kUsage << usage_lines(kSensitivityOptions);
      return 0;
    }
    if (!args.positionals().empty()) throw Error(std::string("unexpected arguments\n") + kUsage);
    return run_sensitivity(args);
  }
  const std::vector<OptionSpec> options_table = with_inversion_options(kOptions);
  const Arguments args(argc, argv, 2, options_table);
  if (args.has("help")) {
    std::cout << kUsage << usage_lines(options_table);
    return 0;
  }
  return run_evaluation(args);
}

}  // namespace meshinv::cli
