// meshinv reconstruct: one photo (or a --batch list) into a textured mesh with its report and
// pictures, by the job of core/reconstruction/reconstruction_job.h (GAN inversion or --no-prior).
#include <chrono>
#include <filesystem>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <utility>

#include "core/reconstruction/batch_run.h"
#include "core/reconstruction/reconstruction_job.h"
#include "geometry/elapsed.h"
#include "geometry/error.h"
#include "tools/arguments.h"
#include "tools/cancellation_signals.h"
#include "tools/commands.h"
#include "tools/inversion_arguments.h"
#include "tools/progress_bar.h"

namespace meshinv::cli {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using reconstruction::CameraFrame;
using reconstruction::JobCamera;
using reconstruction::ReconstructionJob;
using reconstruction::ReconstructionMethod;
using OutputOptions = reconstruction::ReconstructionOutputOptions;

// The method's options (tools/inversion_arguments.h) come after these.
const std::vector<OptionSpec> kCommandOptions = {
    {"mask", true,
     "silhouette image (default: the photo's alpha channel if not opaque, else segmented)"},
    {"segmenter", true, "IS-Net model for photos without a mask (default: as `meshinv segment`)"},
    {"class", true, "class index (required for a class-conditional model)"},
    {"camera", true, "camera JSON of the 256² crop (method-reference §3; default: from the mask)"},
    {"photo-camera", true, "camera JSON of the whole photo (as `dataset render` writes)"},
    {"subdivide", true, "subdivision levels of the output mesh, wedge UVs kept (default 0)"},
    {"scheme", true, "subdivision scheme: loop (default, x4 faces per level) or sqrt3 (x3)"},
    {"frame", true, "frame of mesh.obj/.ply and camera.json: upright (default), photo, canonical"},
    {"quiet", false, "no progress output"},
    {"json-progress", false, "progress as one JSON object per line on stdout"},
    {"batch", true, "CSV list (photo,mask,class,camera; header) instead of PHOTO: a folder each"},
    {"shard", true, "with --batch: run only items k with k mod N = i (i/N)"},
    {"output", true, "output folder"},
    {"help", false, "show this help"},
};

constexpr char kUsage[] =
    "usage: meshinv reconstruct PHOTO [--mask M | --segmenter S] [--model MODEL] [--class K] [--camera cam.json]\n"
    "       [--seed S] [--iterations a,b,c,d] [...] [--quiet | --json-progress] -o out/\n"
    "       meshinv reconstruct PHOTO --no-prior [--rings 31|16] [...] -o out/\n"
    "       meshinv reconstruct --batch list.csv [--shard i/N] [--model MODEL] [...] -o outdir/\n"
    "       meshinv reconstruct join outdir/ [--allow-missing]\n";

// Refuses options that do not go together, before anything is read.
void check_combinations(const Arguments& args, bool batch, bool no_prior) {
  if (batch == (args.positionals().size() == 1) || args.positionals().size() > 1) {
    throw Error(std::string("give one PHOTO or --batch LIST\n") + kUsage);
  }
  if (!batch && args.has("shard")) throw Error("--shard goes with --batch");
  if (no_prior && args.has("class")) {
    throw Error("--class does not apply to --no-prior (there is no model)");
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

// --subdivide, --scheme and --frame, and the texture's size and source.
OutputOptions read_output_options(const Arguments& args, const MethodArguments& method) {
  OutputOptions output = method.output_options();
  output.mesh.subdivision_levels =
      args.get_int("subdivide", 0, 0, postprocess::kMaxSubdivisionLevels);
  output.mesh.scheme =
      args.get_parsed("scheme", postprocess::parse_subdivision_scheme, output.mesh.scheme);
  output.frame = args.get_parsed("frame", reconstruction::parse_output_frame, output.frame);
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

void print_warnings(const reconstruction::JobOutcome& outcome) {
  for (const std::string& warning : outcome.warnings) {
    std::cerr << "meshinv reconstruct: warning: " << warning << "\n";
  }
}

// `started`: when the command started (the shard record's wall seconds count the model's loading).
int run_batch(ReconstructionMethod& method, const Arguments& args, scaleout::Shard shard,
              const std::vector<reconstruction::BatchRow>& rows,
              const OutputOptions& output_options, ProgressBar& progress,
              std::chrono::steady_clock::time_point started) {
  const std::string list = *args.get("batch");
  const bool quiet = args.has("quiet");
  const reconstruction::BatchEvents events{
      [quiet](size_t k, const reconstruction::BatchRow& row,
              const reconstruction::JobOutcome& outcome) {
        print_warnings(outcome);
        if (quiet) return;
        std::cout << "item " << k << ": wrote " << row.output.string() << " (mask IoU "
                  << outcome.result.mask_iou << ")\n";
      },
      [](const std::string& what, const std::string& reason) {
        std::cerr << "meshinv reconstruct: error: " << what << ": " << reason << "\n";
      }};
  const reconstruction::BatchCounts counts =
      reconstruction::run_batch(method, list, rows, output_options, shard,
                                {std::ref(progress), cli_cancellation()}, events);
  std::cout << "batch shard " << shard.name() << ": " << counts.done << " reconstructed, "
            << counts.skipped << " already done, " << counts.failed << " failed\n";
  const std::string output = *args.get("output");
  const fs::path report =
      reconstruction::record_batch_run(list, rows, output, shard, counts, seconds_since(started));
  if (!report.empty()) {
    std::cout << "wrote " << report.string() << "\n";
  } else {
    std::cout << "once every shard has run: meshinv reconstruct join " << output << "\n";
  }
  return counts.failed > 0 ? 1 : 0;
}

}  // namespace

int run_reconstruct_command(int argc, char** argv) {
  if (argc >= 3 && std::string(argv[2]) == "join") return run_reconstruct_join(argc, argv, kUsage);
  const auto started = std::chrono::steady_clock::now();
  const std::vector<OptionSpec> options_table = with_inversion_options(kCommandOptions);
  const Arguments args(argc, argv, 2, options_table);
  if (printed_help(args, kUsage, options_table)) return 0;
  const bool batch = args.has("batch");
  check_combinations(args, batch, args.has("no-prior"));
  const fs::path output(args.require("output"));
  const MethodArguments chosen = read_method_arguments(args);
  const OutputOptions output_options = read_output_options(args, chosen);
  // A bad --shard or list fails before the model loads.
  const scaleout::Shard shard = args.get_shard();
  const std::vector<reconstruction::BatchRow> rows =
      batch ? reconstruction::read_batch_list(*args.get("batch"), output)
            : std::vector<reconstruction::BatchRow>();
  ReconstructionMethod method(chosen.model_path, chosen.options, chosen.direct);
  method.segmenter().set_model(args.get("segmenter"));
  ProgressBar progress = ProgressBar::for_phases(args.has("quiet"), args.has("json-progress"));
  if (batch) return run_batch(method, args, shard, rows, output_options, progress, started);

  const reconstruction::JobOutcome outcome = reconstruction::run_reconstruction_job(
      method, single_job(args, output), output_options, {std::ref(progress), cli_cancellation()});
  print_warnings(outcome);
  const inversion::InversionResult& result = outcome.result;
  const Json done = {{"done", true}, {"output", output.string()}, {"mask_iou", result.mask_iou}};
  if (args.has("json-progress")) {
    std::cout << done.dump() << "\n";
  } else if (!args.has("quiet")) {
    std::cout << "wrote " << output.string() << "/mesh.obj (mask IoU " << result.mask_iou << ", "
              << result.timings.total << " s)\n";
  }
  return 0;
}

}  // namespace meshinv::cli
