// meshinv reconstruct: GAN inversion of one photo into a textured mesh (method-reference §5, §6,
// §9), with a report, pictures and loss curves. Every output appears together or not at all.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <tuple>
#include <utility>

#include "core/inversion/inverter.h"
#include "core/prior/generator_file.h"
#include "core/render/turntable.h"
#include "geometry/camera_json.h"
#include "geometry/contact_sheet.h"
#include "geometry/error.h"
#include "geometry/mesh_arrays.h"
#include "geometry/mesh_io.h"
#include "geometry/npy.h"
#include "geometry/postprocess/postprocess.h"
#include "geometry/texture_image.h"
#include "tools/arguments.h"
#include "tools/commands.h"
#include "tools/file_hash.h"
#include "tools/loss_curves_svg.h"

namespace meshinv::cli {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

const std::vector<OptionSpec> kOptions = {
    {"mask", true, "silhouette image (default: the photo's alpha channel)"},
    {"model", true, "generator model (.safetensors, from tools/convert_checkpoint.py)"},
    {"class", true, "class index (required for a class-conditional model)"},
    {"camera", true,
     "camera JSON of the pre-processed 256² crop (method-reference §3); default: estimated from "
     "the mask"},
    {"seed", true, "seed of the z candidates and the Chamfer subsampling (default 1234)"},
    {"init-samples", true, "random z candidates scored for the start (default 500)"},
    {"init-finalists", true,
     "candidates scored by the full objective after screening all by the mask and latent terms "
     "(default 10; 0: all by the full objective, as the reference)"},
    {"iterations", true,
     "iterations per stage, comma-separated, 1 to 4 stages (default 50,50,50,50)"},
    {"smoothness", false, "add the smoothness term (weight 5e-5; off in the reference)"},
    {"raw-quaternion", false, "reference quirk: optimise the quaternion unnormalised"},
    {"threads", true, "threads for rendering and losses (default: all)"},
    {"subdivide", true, "subdivision levels of the output mesh, wedge UVs kept (default 0)"},
    {"scheme", true, "subdivision scheme: loop (default, x4 faces per level) or sqrt3 (x3)"},
    {"quiet", false, "no progress output"},
    {"json-progress", false, "progress as one JSON object per line on stdout"},
    {"batch", true,
     "CSV list (photo,mask,class,camera; header first) instead of PHOTO: one "
     "subfolder per photo, finished ones skipped"},
    {"shard", true, "with --batch: run only items k with k mod N = i (i/N)"},
    {"output", true, "output folder"},
    {"help", false, "show this help"},
};
constexpr char kUsage[] =
    "usage: meshinv reconstruct PHOTO [--mask M] --model MODEL [--class K] [--camera cam.json]\n"
    "       [--seed S] [--init-samples N] [--init-finalists K] [--iterations a,b,c,d]\n"
    "       [--quiet | --json-progress] -o out/\n"
    "       meshinv reconstruct --batch list.csv [--shard i/N] --model MODEL [...] -o outdir/\n";

std::vector<int> parse_iterations(const std::string& text) {
  std::vector<int> stages;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    size_t used = 0;
    int n = -1;
    try {
      n = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size() || item.empty() || n < 0) {
      throw Error("option --iterations expects 1 to 4 comma-separated counts ≥ 0, got '" + text +
                  "'");
    }
    stages.push_back(n);
  }
  if (stages.empty() || stages.size() > 4) {
    throw Error("option --iterations expects 1 to 4 comma-separated counts ≥ 0, got '" + text +
                "'");
  }
  return stages;
}

// A staging folder inside the output folder; its files are renamed into place by commit(), and it
// is removed (with anything left in it) otherwise.
class StagingFolder {
 public:
  explicit StagingFolder(const fs::path& output) : output_(output) {
    std::error_code error;
    created_ = !fs::exists(output, error);
    fs::create_directories(output, error);
    if (error || !fs::is_directory(output)) {
      throw file_error(output.string(), "cannot create the output folder" +
                                            (error ? ": " + error.message() : std::string()));
    }
    path_ = output / (".reconstruct-partial-" + std::to_string(::getpid()));
    fs::create_directory(path_, error);
    if (error) throw file_error(output.string(), "cannot write here: " + error.message());
  }
  ~StagingFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
    if (created_ && !committed_) fs::remove(output_, ignored);  // only if still empty
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  // Moves every file into the output folder.
  void commit() {
    for (const auto& entry : fs::directory_iterator(path_)) {
      std::error_code error;
      fs::rename(entry.path(), output_ / entry.path().filename(), error);
      if (error) {
        throw file_error((output_ / entry.path().filename()).string(),
                         "cannot write: " + error.message());
      }
    }
    committed_ = true;
  }

 private:
  fs::path output_, path_;
  bool created_ = false, committed_ = false;
};

class ProgressDisplay {
 public:
  ProgressDisplay(bool quiet, bool json) : quiet_(quiet), json_(json), tty_(::isatty(2) != 0) {}
  void operator()(const inversion::Progress& p) {
    if (quiet_) return;
    if (json_) {
      std::cout
          << Json{{"phase", p.phase}, {"step", p.step}, {"steps", p.steps}, {"loss", p.loss}}.dump()
          << "\n"
          << std::flush;
      return;
    }
    const bool done = p.step == p.steps;
    if (!tty_ && !done) return;  // logs get one line per phase
    const auto now = std::chrono::steady_clock::now();
    if (tty_ && !done && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    constexpr int kBar = 30;
    const int filled = p.steps > 0 ? kBar * p.step / p.steps : kBar;
    std::fprintf(stderr, "\r%-8s [%s%s] %4d/%-4d loss %.5g%s", p.phase.c_str(),
                 std::string(size_t(filled), '#').c_str(),
                 std::string(size_t(kBar - filled), '.').c_str(), p.step, p.steps, p.loss,
                 done ? "\n" : "");
    std::fflush(stderr);
  }

 private:
  bool quiet_, json_, tty_;
  std::chrono::steady_clock::time_point last_{};
};

Json terms_json(const inversion::LossTerms& t) {
  return {{"total", t.total},
          {"chamfer_mask", t.chamfer_mask},
          {"chamfer_texture_pixel", t.chamfer_texture_pixel},
          {"latent", t.latent},
          {"smoothness", t.smoothness}};
}

Json camera_json(const WeakPerspectiveCamera<float>& c) {
  return {{"scale", c.scale},
          {"translation", {c.tx, c.ty}},
          {"rotation", {c.quaternion[0], c.quaternion[1], c.quaternion[2], c.quaternion[3]}}};
}

Json term_option(const loss::LossTerm& term) {
  return {{"enabled", term.enabled}, {"weight", term.weight}};
}

Json report_json(const inversion::InversionResult& r, const inversion::InversionOptions& options,
                 const std::string& photo, const std::string& model, const std::string& hash,
                 const prior::GeneratorConfig& config) {
  Json stages = Json::array();
  for (const inversion::StageLog& stage : r.stages) {
    Json iterations = Json::array();
    for (const inversion::LossTerms& t : stage.losses) iterations.push_back(terms_json(t));
    stages.push_back({{"latent_learning_rate", stage.latent_learning_rate},
                      {"pose_learning_rate", stage.pose_learning_rate},
                      {"iterations", iterations.size()},
                      {"final", stage.losses.empty() ? Json() : terms_json(stage.losses.back())},
                      {"losses", iterations},
                      {"seconds", stage.seconds},
                      {"warning", stage.warning}});
  }
  Json camera_estimate;
  if (r.camera_estimate) {
    camera_estimate = {{"hypotheses", r.camera_estimate->hypotheses},
                       {"search_mask_loss", r.camera_estimate->search_loss},
                       {"refined_mask_loss", r.camera_estimate->refined_loss}};
  }
  const loss::LossOptions& l = options.losses;
  return {
      {"photo", photo},
      {"model",
       {{"path", model},
        {"fnv1a64", hash},
        {"latent_dim", config.latent_dim},
        {"class_count", config.class_count},
        {"mesh_resolution", config.mesh_resolution},
        {"texture_resolution", config.texture_resolution}}},
      {"class", r.class_index},
      {"mask_iou", r.mask_iou},
      {"initial_camera", camera_json(r.initial_camera)},
      {"camera", camera_json(r.camera)},
      {"camera_source", r.camera_estimate ? "estimated from the mask" : "given"},
      {"camera_estimate", camera_estimate},
      {"z", std::vector<float>(r.z.data(), r.z.data() + r.z.size())},
      {"crop", {{"x0", r.input.crop.x0}, {"y0", r.input.crop.y0}, {"side", r.input.crop.side}}},
      {"initial_losses", terms_json(r.initial_losses)},
      {"final_losses", terms_json(r.final_losses)},
      {"stages", stages},
      {"timings_seconds",
       {{"prepare", r.timings.prepare},
        {"camera", r.timings.camera},
        {"initialisation", r.timings.initialisation},
        {"optimisation", r.timings.optimisation},
        {"total", r.timings.total}}},
      {"options",
       {{"image_size", options.image_size},
        {"init_samples", options.init_samples},
        {"init_finalists", r.init_finalists},
        {"iterations", options.iterations},
        {"seed", options.seed},
        {"quaternion", options.quaternion_mode == QuaternionMode::raw ? "raw" : "normalized"},
        {"chamfer_mask", term_option(l.chamfer_mask)},
        {"chamfer_texture_pixel", term_option(l.chamfer_texture_pixel)},
        {"chamfer_texture_feature",
         {{"enabled", false},
          {"weight", l.chamfer_texture_feature.weight},
          {"note", "needs VGG-19 weights; not loaded"}}},
        {"latent", term_option(l.latent)},
        {"smoothness", term_option(l.smoothness)}}},
      {"warnings", r.warnings},
  };
}

// The render (colours x/2 + 1/2) over the pre-processed photo where the mesh covers it.
Image overlay_picture(const inversion::InversionResult& r) {
  constexpr float kRenderOpacity = 0.7f;
  Image picture = r.input.image;
  for (int y = 0; y < picture.height; ++y) {
    for (int x = 0; x < picture.width; ++x) {
      const float a = kRenderOpacity * r.rendered_mask.at(x, y, 0);
      for (int c = 0; c < 3; ++c) {
        picture.at(x, y, c) =
            (1 - a) * picture.at(x, y, c) + a * image_value(r.rendered_image.at(x, y, c));
      }
    }
  }
  return picture;
}

// One photo to reconstruct into `output`.
struct Job {
  std::string photo;
  std::optional<std::string> mask, camera;
  std::optional<std::int64_t> class_index;
  fs::path output;
};

struct Model {
  std::string path, hash;
  prior::GeneratorConfig config;
};

// Reads and checks the job's input (before the long inversion), inverts, writes every output.
inversion::InversionResult reconstruct_one(inversion::Inverter& inverter, const Job& job,
                                           const Model& model,
                                           const postprocess::PostprocessOptions& mesh_options,
                                           ProgressDisplay& display) {
  const inversion::InversionOptions& options = inverter.options();
  const PhotoAndMask input = read_photo_and_mask(job.photo, job.mask);
  std::optional<WeakPerspectiveCamera<float>> camera;
  if (job.camera) camera = read_camera_json(*job.camera);
  try {
    inversion::prepare_photo(input.photo, input.mask, options.image_size);
  } catch (const Error& error) {
    throw file_error(job.mask.value_or(job.photo), error.what());
  }
  if (model.config.class_count > 0 && !job.class_index) {
    throw Error("the model is class-conditional: give --class in [0, " +
                std::to_string(model.config.class_count) + ")");
  }
  StagingFolder staging(job.output);
  const inversion::InversionResult result =
      inverter.invert(input.photo, input.mask, job.class_index, camera, std::ref(display));

  // The output mesh: the template with the inverted vertices, welded, checked (closed, manifold,
  // outward, self-intersections) and optionally subdivided, wedge UVs kept.
  Mesh mesh = inverter.template_mesh();
  set_mesh_vertices(mesh, result.vertices);
  const postprocess::PostprocessReport mesh_checks = postprocess::postprocess(mesh, mesh_options);
  const Image texture = image_from_texture(result.texture);
  write_textured_mesh(staging.file("mesh.obj"), mesh, texture);
  write_textured_mesh(staging.file("mesh.ply"), mesh, texture);

  MeshArrays arrays = extract_mesh_arrays(mesh);
  render::RenderSettings settings;
  settings.width = settings.height = options.image_size;
  settings.threads = options.threads;
  const std::vector<Image> views = render::render_turntable(arrays, result.texture, settings);
  write_image(staging.file("turntable.png"), contact_sheet(views, 4));
  write_image(staging.file("overlay.png"), overlay_picture(result));
  write_camera_json(staging.file("camera.json"), result.camera);
  write_npy(staging.file("z.npy"),
            {{1, size_t(result.z.size())},
             std::vector<float>(result.z.data(), result.z.data() + result.z.size())});
  {
    std::ofstream svg(staging.file("loss.svg"));
    svg << loss_curves_svg(result.stages, options.losses);
    // report.json last: its presence marks a finished item for --batch.
    std::ofstream report(staging.file("report.json"));
    Json json = report_json(result, options, job.photo, model.path, model.hash, model.config);
    json["mesh_checks"] =
        Json::parse(postprocess::postprocess_report_json(mesh_checks, mesh_options));
    report << json.dump(2) << "\n";
    if (!svg || !report) throw file_error(job.output.string(), "cannot write the report");
  }
  staging.commit();
  for (const std::string& warning : result.warnings) {
    std::cerr << "meshinv reconstruct: warning: " << warning << "\n";
  }
  for (const std::string& warning : mesh_checks.warnings) {
    std::cerr << "meshinv reconstruct: warning: output mesh: " << warning << "\n";
  }
  return result;
}

// CSV rows `photo,mask,class,camera` (a header line first; mask, class and camera may be empty;
// relative paths are relative to the list's folder). Each item goes to output/<photo stem>/.
std::vector<Job> read_batch(const std::string& path, const fs::path& output) {
  std::ifstream in(path);
  if (!in) throw file_error(path, "cannot read the batch list");
  const fs::path folder = fs::path(path).parent_path();
  auto resolve = [&](const std::string& p) {
    return fs::path(p).is_absolute() || folder.empty() ? p : (folder / p).string();
  };
  std::vector<Job> jobs;
  std::string line;
  std::getline(in, line);  // header
  for (int row = 2; std::getline(in, line); ++row) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> fields;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) fields.push_back(cell);
    fields.resize(4);
    if (fields[0].empty()) throw file_error(path, "row " + std::to_string(row) + " has no photo");
    Job job;
    job.photo = resolve(fields[0]);
    if (!fields[1].empty()) job.mask = resolve(fields[1]);
    if (!fields[2].empty()) {
      size_t used = 0;
      try {
        job.class_index = std::stoll(fields[2], &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != fields[2].size()) {
        throw file_error(
            path, "row " + std::to_string(row) + ": class '" + fields[2] + "' is not an integer");
      }
    }
    if (!fields[3].empty()) job.camera = resolve(fields[3]);
    job.output = output / fs::path(fields[0]).stem();
    jobs.push_back(job);
  }
  return jobs;
}

// "i/N" with 0 ≤ i < N.
std::pair<int, int> parse_shard(const std::string& text) {
  const size_t slash = text.find('/');
  try {
    if (slash != std::string::npos) {
      size_t a = 0, b = 0;
      const int i = std::stoi(text.substr(0, slash), &a);
      const int n = std::stoi(text.substr(slash + 1), &b);
      if (a == slash && b == text.size() - slash - 1 && n >= 1 && i >= 0 && i < n) return {i, n};
    }
  } catch (const std::exception&) {
  }
  throw Error("option --shard expects i/N with 0 <= i < N, got '" + text + "'");
}

}  // namespace

int run_reconstruct_command(int argc, char** argv) {
  const Arguments args(argc, argv, 2, kOptions);
  if (args.has("help")) {
    std::cout << kUsage << usage_lines(kOptions);
    return 0;
  }
  const bool batch = args.has("batch");
  if (batch == (args.positionals().size() == 1) || args.positionals().size() > 1) {
    throw Error(std::string("give one PHOTO or --batch LIST\n") + kUsage);
  }
  if (!batch && args.has("shard")) throw Error("--shard goes with --batch");
  Model model{args.require("model"), "", {}};
  const fs::path output(args.require("output"));
  if (args.has("quiet") && args.has("json-progress")) {
    throw Error("give at most one of --quiet and --json-progress");
  }
  inversion::InversionOptions options;
  if (args.has("seed")) {
    const double seed = *args.get_number("seed");
    if (seed < 0 || seed != std::floor(seed)) throw Error("option --seed must be an integer ≥ 0");
    options.seed = std::uint64_t(seed);
  }
  options.init_samples = args.get_int("init-samples", inversion::kInitSamples);
  if (options.init_samples < 0) throw Error("option --init-samples must be ≥ 0");
  options.init_finalists = args.get_int("init-finalists", inversion::kInitFinalists);
  if (options.init_finalists < 0) throw Error("option --init-finalists must be ≥ 0");
  if (args.has("iterations")) options.iterations = parse_iterations(*args.get("iterations"));
  options.losses.smoothness.enabled = args.has("smoothness");
  if (args.has("raw-quaternion")) options.quaternion_mode = QuaternionMode::raw;
  options.threads = args.get_int("threads", 0);
  if (options.threads < 0) throw Error("option --threads must be ≥ 0");
  postprocess::PostprocessOptions mesh_options;
  mesh_options.subdivision_levels = args.get_int("subdivide", 0);
  if (mesh_options.subdivision_levels < 0 ||
      mesh_options.subdivision_levels > postprocess::kMaxSubdivisionLevels) {
    throw Error("option --subdivide must be in [0, " +
                std::to_string(postprocess::kMaxSubdivisionLevels) + "]");
  }
  if (args.has("scheme")) {
    mesh_options.scheme = postprocess::parse_subdivision_scheme(*args.get("scheme"));
  }

  std::vector<Job> jobs;
  int shard = 0, shards = 1;
  if (batch) {
    if (args.has("class") || args.has("mask") || args.has("camera")) {
      throw Error("with --batch, the mask, class and camera come from the list's columns");
    }
    if (args.has("shard")) std::tie(shard, shards) = parse_shard(*args.get("shard"));
    jobs = read_batch(*args.get("batch"), output);
  } else {
    Job job{args.positionals()[0], args.get("mask"), args.get("camera"), std::nullopt, output};
    if (args.has("class")) job.class_index = args.get_int("class", 0);
    jobs.push_back(job);
  }

  model.hash = file_hash(model.path);
  auto generator = prior::load_generator(model.path);
  model.config = generator->config();
  inversion::Inverter inverter(std::move(generator), options);
  ProgressDisplay display(args.has("quiet"), args.has("json-progress"));
  if (!batch) {
    const inversion::InversionResult result =
        reconstruct_one(inverter, jobs[0], model, mesh_options, display);
    if (args.has("json-progress")) {
      std::cout
          << Json{{"done", true}, {"output", output.string()}, {"mask_iou", result.mask_iou}}.dump()
          << "\n";
    } else if (!args.has("quiet")) {
      std::cout << "wrote " << output.string() << "/mesh.obj (mask IoU " << result.mask_iou << ", "
                << result.timings.total << " s)\n";
    }
    return 0;
  }
  // Resumable: an item whose report.json exists is done. Items fail one by one.
  int done = 0, skipped = 0, failed = 0;
  for (size_t k = size_t(shard); k < jobs.size(); k += size_t(shards)) {
    const Job& job = jobs[k];
    if (fs::exists(job.output / "report.json")) {
      ++skipped;
      continue;
    }
    try {
      const inversion::InversionResult result =
          reconstruct_one(inverter, job, model, mesh_options, display);
      ++done;
      if (!args.has("quiet")) {
        std::cout << "item " << k << ": wrote " << job.output.string() << " (mask IoU "
                  << result.mask_iou << ")\n";
      }
    } catch (const Error& error) {
      ++failed;
      std::cerr << "meshinv reconstruct: error: item " << k << " (" << job.photo
                << "): " << error.what() << "\n";
    }
  }
  std::cout << "batch shard " << shard << "/" << shards << ": " << done << " reconstructed, "
            << skipped << " already done, " << failed << " failed\n";
  return failed > 0 ? 1 : 0;
}

}  // namespace meshinv::cli
