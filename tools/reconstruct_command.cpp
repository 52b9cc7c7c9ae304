// meshinv reconstruct: GAN inversion of one photo into a textured mesh (method-reference §5, §6,
// §9), or with --no-prior the baseline that fits the mesh and texture maps directly under the
// same losses (core/inversion/direct_fit.h), with a report, pictures and loss curves. Every
// output appears together or not at all.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <new>
#include <nlohmann/json.hpp>
#include <tuple>
#include <utility>

#include "core/inversion/direct_fit.h"
#include "core/inversion/inverter.h"
#include "core/prior/generator_file.h"
#include "core/reconstruction/batch_list.h"
#include "core/reconstruction/default_model.h"
#include "core/reconstruction/file_hash.h"
#include "core/reconstruction/reconstruction_files.h"
#include "geometry/camera_json.h"
#include "geometry/error.h"
#include "geometry/postprocess/postprocess.h"
#include "geometry/user_paths.h"
#include "tools/arguments.h"
#include "tools/cancellation_signals.h"
#include "tools/commands.h"
#include "tools/inversion_arguments.h"
#include "tools/shard.h"

namespace meshinv::cli {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

// The inversion's options (tools/inversion_arguments.h) come after these.
const std::vector<OptionSpec> kCommandOptions = {
    {"mask", true, "silhouette image (default: the photo's alpha channel)"},
    {"model", true,
     "generator model (.safetensors, from tools/convert_checkpoint.py); default: the bundled "
     "prior ($MESHINV_MODEL, else share/meshinv/models/cars_small.safetensors)"},
    {"class", true, "class index (required for a class-conditional model)"},
    {"camera", true,
     "camera JSON of the pre-processed 256² crop (method-reference §3); default: estimated from "
     "the mask"},
    {"photo-camera", true,
     "camera JSON of the whole (square) photo, as `meshinv dataset render` writes it; converted "
     "to the crop's"},
    {"no-prior", false,
     "the no-prior baseline: fit the mesh map and texture directly (no model; "
     "docs/reconstruction.md)"},
    {"rings", true, "with --no-prior: template rings, 31 (cars, default) or 16 (CUB)"},
    {"shape-rate", true,
     "with --no-prior: stage-1 Adam learning rate of the mesh map (later stages keep the "
     "inversion's ratios 1, 1/2, 1/10, 1/20; default 0.01)"},
    {"texture-rate", true,
     "with --no-prior: stage-1 Adam learning rate of the texture logits (default 0.1)"},
    {"texture-start", true,
     "with --no-prior: the start texture, photo-mean (default: the masked photo's mean colour) "
     "or grey"},
    {"subdivide", true, "subdivision levels of the output mesh, wedge UVs kept (default 0)"},
    {"scheme", true, "subdivision scheme: loop (default, x4 faces per level) or sqrt3 (x3)"},
    {"texture-size", true,
     "side of the written texture mesh.png in pixels (default: the model's); with --no-prior "
     "the side of the fitted texture, a multiple of 4 (default 128)"},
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
    "usage: meshinv reconstruct PHOTO [--mask M] [--model MODEL] [--class K] [--camera cam.json]\n"
    "       [--seed S] [--init-samples N] [--init-finalists K] [--iterations a,b,c,d]\n"
    "       [--mask-loss chamfer|iou|l1] [--texture-loss chamfer|l1] [--silhouette-weight W]\n"
    "       [--spatial-threshold T] [--fixed-camera]\n"
    "       [--quiet | --json-progress] -o out/\n"
    "       meshinv reconstruct PHOTO --no-prior [--rings 31|16] [--texture-size 128] [...] -o "
    "out/\n"
    "       meshinv reconstruct --batch list.csv [--shard i/N] [--model MODEL] [...] -o outdir/\n";

class ProgressDisplay {
 public:
  ProgressDisplay(bool quiet, bool json) : quiet_(quiet), json_(json), tty_(::isatty(2) != 0) {}
  void operator()(const inversion::Progress& p) {
    cli_cancellation().throw_if_requested();  // SIGINT/SIGTERM: unwind, leaving nothing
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

// One photo to reconstruct into `output`.
struct Job {
  std::string photo;
  std::optional<std::string> mask, camera, photo_camera;
  std::optional<std::int64_t> class_index;
  fs::path output;
};

// The method that turns a photo into an InversionResult: the GAN inversion or the no-prior
// baseline, each built once for all jobs.
struct Method {
  std::optional<inversion::Inverter> inverter;
  std::optional<inversion::DirectFitter> direct;

  const inversion::InversionOptions& options() const {
    return inverter ? inverter->options() : direct->options();
  }
  const Mesh& template_mesh() const {
    return inverter ? inverter->template_mesh() : direct->template_mesh();
  }
  inversion::InversionResult run(const PhotoAndMask& input, std::optional<std::int64_t> class_index,
                                 const std::optional<WeakPerspectiveCamera<float>>& camera,
                                 const inversion::ProgressCallback& progress) {
    if (inverter) return inverter->invert(input.photo, input.mask, class_index, camera, progress);
    return direct->fit(input.photo, input.mask, camera, progress);
  }
};

// Reads and checks the job's input (before the long inversion), inverts, writes every output.
inversion::InversionResult reconstruct_one(
    Method& method, const Job& job, const reconstruction::ModelIdentity& model,
    const reconstruction::ReconstructionOutputOptions& output, ProgressDisplay& display) {
  const inversion::InversionOptions& options = method.options();
  const PhotoAndMask input = read_photo_and_mask(job.photo, job.mask);
  std::optional<WeakPerspectiveCamera<float>> camera;
  if (job.camera) camera = read_camera_json(*job.camera);
  inversion::PreparedPhoto prepared;
  try {
    prepared = inversion::prepare_photo(input.photo, input.mask, options.image_size);
  } catch (const Error& error) {
    throw file_error(job.mask.value_or(job.photo), error.what());
  }
  if (job.photo_camera) {
    try {
      camera = inversion::camera_in_crop(read_camera_json(*job.photo_camera), prepared);
    } catch (const Error& error) {
      throw file_error(*job.photo_camera, error.what());
    }
  }
  if (method.inverter && model.config.class_count > 0 && !job.class_index) {
    throw Error("the model is class-conditional: give --class in [0, " +
                std::to_string(model.config.class_count) + ")");
  }
  reconstruction::StagingFolder staging(job.output,
                                        reconstruction::reconstruction_folder_contents());
  const inversion::InversionResult result =
      method.run(input, job.class_index, camera, std::ref(display));
  const reconstruction::ReconstructionOutput written = reconstruction::write_reconstruction(
      staging, method.template_mesh(), result, options, job.photo, model, output,
      method.direct ? &method.direct->direct_options() : nullptr);
  for (const std::string& warning : result.warnings) {
    std::cerr << "meshinv reconstruct: warning: " << warning << "\n";
  }
  for (const std::string& warning : written.mesh_checks.warnings) {
    std::cerr << "meshinv reconstruct: warning: output mesh: " << warning << "\n";
  }
  return result;
}

}  // namespace

int run_reconstruct_command(int argc, char** argv) {
  const std::vector<OptionSpec> options_table = with_inversion_options(kCommandOptions);
  const Arguments args(argc, argv, 2, options_table);
  if (args.has("help")) {
    std::cout << kUsage << usage_lines(options_table);
    return 0;
  }
  const bool batch = args.has("batch");
  if (batch == (args.positionals().size() == 1) || args.positionals().size() > 1) {
    throw Error(std::string("give one PHOTO or --batch LIST\n") + kUsage);
  }
  if (!batch && args.has("shard")) throw Error("--shard goes with --batch");
  const bool no_prior = args.has("no-prior");
  for (const char* option :
       {"model", "class", "init-samples", "init-finalists", "raw-quaternion"}) {
    if (no_prior && args.has(option)) {
      throw Error(std::string("--") + option + " does not apply to --no-prior (there is no model)");
    }
  }
  refuse_ablations_with_no_prior(args, no_prior);
  for (const char* option : {"rings", "texture-start", "shape-rate", "texture-rate"}) {
    if (!no_prior && args.has(option)) {
      throw Error(std::string("--") + option + " goes with --no-prior");
    }
  }
  if (args.has("camera") && args.has("photo-camera")) {
    throw Error("give at most one of --camera and --photo-camera");
  }
  reconstruction::ModelIdentity model;
  if (!no_prior) {
    model.path = args.has("model") ? *args.get("model") : reconstruction::default_model_path();
  }
  const fs::path output(args.require("output"));
  if (args.has("quiet") && args.has("json-progress")) {
    throw Error("give at most one of --quiet and --json-progress");
  }
  const inversion::InversionOptions options = read_inversion_options(
      args, no_prior ? inversion::direct_fit_inversion_options() : inversion::InversionOptions());
  reconstruction::ReconstructionOutputOptions output_options;
  output_options.mesh.subdivision_levels = args.get_int("subdivide", 0);
  if (output_options.mesh.subdivision_levels < 0 ||
      output_options.mesh.subdivision_levels > postprocess::kMaxSubdivisionLevels) {
    throw Error("option --subdivide must be in [0, " +
                std::to_string(postprocess::kMaxSubdivisionLevels) + "]");
  }
  if (args.has("scheme")) {
    output_options.mesh.scheme = postprocess::parse_subdivision_scheme(*args.get("scheme"));
  }
  inversion::DirectFitOptions direct;
  if (no_prior) {
    direct.template_rings = args.get_int("rings", inversion::kDirectTemplateRings);
    direct.texture_resolution = args.get_int("texture-size", inversion::kDirectTextureResolution);
    if (args.has("texture-start")) {
      direct.texture_start = inversion::parse_texture_start(*args.get("texture-start"));
    }
    const auto scale_rates = [&](const char* option, std::vector<float>& rates) {
      if (!args.has(option)) return;
      const double first = *args.get_number(option);
      if (!(first > 0)) throw Error(std::string("option --") + option + " must be > 0");
      const float factor = float(first / rates[0]);
      for (float& rate : rates) rate *= factor;
    };
    scale_rates("shape-rate", direct.shape_learning_rates);
    scale_rates("texture-rate", direct.texture_learning_rates);
    inversion::validate(direct, options.iterations.size());
  } else {
    output_options.texture_size = args.get_int("texture-size", 0);
  }
  if (output_options.texture_size < 0 ||
      output_options.texture_size > reconstruction::kMaxTextureSize) {
    throw Error("option --texture-size must be in [0, " +
                std::to_string(reconstruction::kMaxTextureSize) + "]");
  }

  std::vector<Job> jobs;
  std::vector<reconstruction::BatchRow> rows;  // core/reconstruction/batch_list.h
  int shard = 0, shards = 1;
  if (batch) {
    if (args.has("class") || args.has("mask") || args.has("camera") || args.has("photo-camera")) {
      throw Error("with --batch, the mask, class and camera come from the list's columns");
    }
    if (args.has("shard")) std::tie(shard, shards) = parse_shard(*args.get("shard"));
    rows = reconstruction::read_batch_list(*args.get("batch"), output);
  } else {
    Job job{args.positionals()[0],    args.get("mask"), args.get("camera"),
            args.get("photo-camera"), std::nullopt,     output};
    if (args.has("class")) job.class_index = args.get_int("class", 0);
    jobs.push_back(job);
  }

  Method method;
  if (no_prior) {
    method.direct.emplace(options, direct);
  } else {
    model.hash = reconstruction::file_hash(model.path);
    auto generator = prior::load_generator(model.path);
    model.config = generator->config();
    method.inverter.emplace(std::move(generator), options);
  }
  ProgressDisplay display(args.has("quiet"), args.has("json-progress"));
  if (!batch) {
    const inversion::InversionResult result =
        reconstruct_one(method, jobs[0], model, output_options, display);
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
  // Resumable: an item whose done marker (report.json) exists is done. Items fail one by one.
  const reconstruction::FolderContents contents = reconstruction::reconstruction_folder_contents();
  int done = 0, skipped = 0, failed = 0;
  for (size_t k = size_t(shard); k < rows.size(); k += size_t(shards)) {
    cli_cancellation().throw_if_requested();
    const reconstruction::BatchRow& row = rows[k];
    if (!row.error.empty()) {
      ++failed;
      std::cerr << "meshinv reconstruct: error: item " << k << " (" << *args.get("batch") << " row "
                << row.row << "): " << row.error << "\n";
      continue;
    }
    if (reconstruction::holds_finished_output(row.output, contents)) {
      ++skipped;
      continue;
    }
    const Job job{row.photo, row.mask, row.camera, std::nullopt, row.class_index, row.output};
    try {
      const inversion::InversionResult result =
          reconstruct_one(method, job, model, output_options, display);
      ++done;
      if (!args.has("quiet")) {
        std::cout << "item " << k << ": wrote " << job.output.string() << " (mask IoU "
                  << result.mask_iou << ")\n";
      }
    } catch (const Cancelled&) {
      throw;
    } catch (const std::exception& error) {  // any failure, bad_alloc included, is the item's
      ++failed;
      const bool memory = dynamic_cast<const std::bad_alloc*>(&error) != nullptr;
      std::cerr << "meshinv reconstruct: error: item " << k << " (" << job.photo
                << "): " << (memory ? "out of memory" : with_user_paths(error.what())) << "\n";
    }
  }
  std::cout << "batch shard " << shard << "/" << shards << ": " << done << " reconstructed, "
            << skipped << " already done, " << failed << " failed\n";
  return failed > 0 ? 1 : 0;
}

}  // namespace meshinv::cli
