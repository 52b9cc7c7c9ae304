// meshinv reconstruct: GAN inversion of one photo into a textured mesh (method-reference §5, §6,
// §9), or with --no-prior the baseline that fits the mesh and texture maps directly under the
// same losses (core/inversion/direct_fit.h), with a report, pictures and loss curves. Every
// output appears together or not at all.
#include <filesystem>
#include <functional>
#include <iostream>
#include <new>
#include <nlohmann/json.hpp>
#include <tuple>

#include "core/reconstruction/batch_list.h"
#include "core/reconstruction/default_model.h"
#include "core/reconstruction/reconstruction_job.h"
#include "geometry/error.h"
#include "geometry/user_paths.h"
#include "tools/arguments.h"
#include "tools/cancellation_signals.h"
#include "tools/commands.h"
#include "tools/inversion_arguments.h"
#include "tools/progress_bar.h"
#include "tools/shard.h"

namespace meshinv::cli {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using reconstruction::CameraFrame;
using reconstruction::JobCamera;
using reconstruction::ReconstructionJob;
using reconstruction::ReconstructionMethod;
using OutputOptions = reconstruction::ReconstructionOutputOptions;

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

// Refuses options that do not go together, before anything is read.
void check_combinations(const Arguments& args, bool batch, bool no_prior) {
  if (batch == (args.positionals().size() == 1) || args.positionals().size() > 1) {
    throw Error(std::string("give one PHOTO or --batch LIST\n") + kUsage);
  }
  if (!batch && args.has("shard")) throw Error("--shard goes with --batch");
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
  if (args.has("quiet") && args.has("json-progress")) {
    throw Error("give at most one of --quiet and --json-progress");
  }
  if (batch &&
      (args.has("class") || args.has("mask") || args.has("camera") || args.has("photo-camera"))) {
    throw Error("with --batch, the mask, class and camera come from the list's columns");
  }
}

// --subdivide, --scheme and (for the GAN inversion) --texture-size, checked by
// reconstruction::validate() one option at a time, so that its message can name the option.
OutputOptions read_output_options(const Arguments& args, bool no_prior) {
  OutputOptions output;
  const auto validate = [&output](const char* option) {
    try {
      reconstruction::validate(output);
    } catch (const Error& error) {
      throw Error(std::string("option --") + option + ": " + error.what());
    }
  };
  output.mesh.subdivision_levels = args.get_int("subdivide", 0);
  validate("subdivide");
  if (args.has("scheme")) {
    output.mesh.scheme = postprocess::parse_subdivision_scheme(*args.get("scheme"));
  }
  if (!no_prior) output.texture_size = args.get_int("texture-size", 0);
  validate("texture-size");
  return output;
}

ReconstructionJob single_job(const Arguments& args, const fs::path& output) {
  ReconstructionJob job;
  job.photo = args.positionals()[0];
  job.mask = args.get("mask");
  if (const auto camera = args.get("camera")) {
    job.camera = JobCamera::from_file(CameraFrame::crop, *camera);
  } else if (const auto photo_camera = args.get("photo-camera")) {
    job.camera = JobCamera::from_file(CameraFrame::photo, *photo_camera);
  }
  if (args.has("class")) job.class_index = args.get_int("class", 0);
  job.class_source = "--class";
  job.output = output;
  return job;
}

inversion::InversionResult reconstruct_one(ReconstructionMethod& method,
                                           const ReconstructionJob& job,
                                           const OutputOptions& output, ProgressBar& progress) {
  const reconstruction::JobControl control{std::ref(progress), cli_cancellation()};
  reconstruction::JobOutcome outcome =
      reconstruction::run_reconstruction_job(method, job, output, control);
  for (const std::string& warning : outcome.warnings) {
    std::cerr << "meshinv reconstruct: warning: " << warning << "\n";
  }
  return std::move(outcome.result);
}

// The batch job of a list row (core/reconstruction/batch_list.h).
ReconstructionJob batch_job(const reconstruction::BatchRow& row) {
  ReconstructionJob job;
  job.photo = row.photo;
  job.mask = row.mask;
  if (row.camera) job.camera = JobCamera::from_file(CameraFrame::crop, *row.camera);
  job.class_index = row.class_index;
  job.class_source = "the class column";
  job.output = row.output;
  return job;
}

// Every item of this shard not done yet; an item's failure, whatever its kind, and a bad row are
// reported and the batch goes on. Resumable: an item whose done marker (report.json) exists is
// done.
int run_batch(ReconstructionMethod& method, const std::string& list,
              const std::vector<reconstruction::BatchRow>& rows, const OutputOptions& output,
              int shard, int shards, bool quiet, ProgressBar& progress) {
  const reconstruction::FolderContents contents = reconstruction::reconstruction_folder_contents();
  int done = 0, skipped = 0, failed = 0;
  for (size_t k = size_t(shard); k < rows.size(); k += size_t(shards)) {
    cli_cancellation().throw_if_requested();
    const reconstruction::BatchRow& row = rows[k];
    if (!row.error.empty()) {
      ++failed;
      std::cerr << "meshinv reconstruct: error: item " << k << " (" << list << " row " << row.row
                << "): " << row.error << "\n";
      continue;
    }
    if (reconstruction::holds_finished_output(row.output, contents)) {
      ++skipped;
      continue;
    }
    try {
      const inversion::InversionResult result =
          reconstruct_one(method, batch_job(row), output, progress);
      ++done;
      if (!quiet) {
        std::cout << "item " << k << ": wrote " << row.output.string() << " (mask IoU "
                  << result.mask_iou << ")\n";
      }
    } catch (const Cancelled&) {
      throw;
    } catch (const std::exception& error) {
      ++failed;
      const bool memory = dynamic_cast<const std::bad_alloc*>(&error) != nullptr;
      std::cerr << "meshinv reconstruct: error: item " << k << " (" << row.photo
                << "): " << (memory ? "out of memory" : with_user_paths(error.what())) << "\n";
    }
  }
  std::cout << "batch shard " << shard << "/" << shards << ": " << done << " reconstructed, "
            << skipped << " already done, " << failed << " failed\n";
  return failed > 0 ? 1 : 0;
}

}  // namespace

int run_reconstruct_command(int argc, char** argv) {
  const std::vector<OptionSpec> options_table = with_inversion_options(kCommandOptions);
  const Arguments args(argc, argv, 2, options_table);
  if (args.has("help")) {
    std::cout << kUsage << usage_lines(options_table);
    return 0;
  }
  const bool batch = args.has("batch"), no_prior = args.has("no-prior");
  check_combinations(args, batch, no_prior);
  std::optional<std::string> model_path;
  if (!no_prior) {
    model_path = args.has("model") ? *args.get("model") : reconstruction::default_model_path();
  }
  const fs::path output(args.require("output"));
  const inversion::InversionOptions options = read_inversion_options(
      args, no_prior ? inversion::direct_fit_inversion_options() : inversion::InversionOptions());
  const OutputOptions output_options = read_output_options(args, no_prior);
  const inversion::DirectFitOptions direct =
      no_prior ? read_direct_fit_options(args, options.iterations.size())
               : inversion::DirectFitOptions();

  int shard = 0, shards = 1;
  std::vector<reconstruction::BatchRow> rows;
  if (batch) {
    if (args.has("shard")) std::tie(shard, shards) = parse_shard(*args.get("shard"));
    rows = reconstruction::read_batch_list(*args.get("batch"), output);
  }

  ReconstructionMethod method(model_path, options, direct);
  ProgressBar progress = ProgressBar::for_phases(args.has("quiet"), args.has("json-progress"));
  if (batch) {
    return run_batch(method, *args.get("batch"), rows, output_options, shard, shards,
                     args.has("quiet"), progress);
  }
  const inversion::InversionResult result =
      reconstruct_one(method, single_job(args, output), output_options, progress);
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

}  // namespace meshinv::cli
