// meshinv evaluate: reconstructions of a dataset split scored against the dataset's ground truth
// (mask IoUs, surface Chamfer / F-score, voxel 3D IoU, novel views; docs/evaluation.md), resumable
// item by item, with the GAN prior or (--no-prior) the baseline that fits the maps directly. The
// run itself is core/evaluation/evaluation_run.h; this file parses the options, shows progress and
// prints the summary. `meshinv evaluate sensitivity` and `meshinv evaluate compare A/ B/` are in
// evaluate_sensitivity_command.cpp and evaluate_compare_command.cpp.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <tuple>

#include "core/dataset/dataset_manifest.h"
#include "core/dataset/split.h"
#include "core/evaluation/evaluation_header.h"
#include "core/evaluation/evaluation_run.h"
#include "core/evaluation/fid_report.h"
#include "core/evaluation/item_record.h"
#include "core/reconstruction/default_model.h"
#include "core/reconstruction/file_hash.h"
#include "geometry/error.h"
#include "tools/arguments.h"
#include "tools/cancellation_signals.h"
#include "tools/commands.h"
#include "tools/evaluate_subcommands.h"
#include "tools/inversion_arguments.h"
#include "tools/number_list.h"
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

constexpr int kDefaultGridItems = 8;  // items in grid.png

evaluation::RunSelection read_selection(const Arguments& args) {
  if (args.positionals().size() != 1) throw Error(std::string("give one MANIFEST\n") + kUsage);
  evaluation::RunSelection selection;
  selection.manifest = args.positionals()[0];
  selection.split = dataset::parse_split(args.get("split").value_or("val"));
  selection.limit = args.get_int("limit", 0);
  if (selection.limit < 0) throw Error("option --limit must be ≥ 0");
  if (args.has("shard")) {
    std::tie(selection.shard, selection.shards) = parse_shard(*args.get("shard"));
  }
  return selection;
}

// The options that belong to one method only are refused with the other.
void refuse_other_method_options(const Arguments& args, bool no_prior) {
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
}

void read_metric_options(const Arguments& args, const inversion::InversionOptions& options,
                         evaluation::ReconstructionMetricsOptions& metrics) {
  metrics.surface.samples = args.get_int("surface-samples", metrics::kDefaultSurfaceSamples);
  if (metrics.surface.samples < 1) throw Error("option --surface-samples must be ≥ 1");
  metrics.surface.seed = options.seed;
  if (args.has("thresholds")) {
    metrics.surface.thresholds = parse_positive_numbers("thresholds", *args.get("thresholds"));
  }
  metrics.voxel_resolution = args.get_int("voxels", metrics::kDefaultVoxelResolution);
  if (metrics.voxel_resolution < 2 || metrics.voxel_resolution > 1024) {
    throw Error("option --voxels must be in [2, 1024]");
  }
  metrics.views.threads = options.threads;
}

void read_fid_network(const Arguments& args, std::optional<evaluation::FidNetwork>& fid) {
  if (const auto weights = args.get("inception")) {
    const int size = args.get_int("inception-size", evaluation::kInceptionInputSize);
    fid.emplace(evaluation::FidNetwork{*weights, reconstruction::file_hash(*weights),
                                       evaluation::InceptionFeatures(*weights, size)});
  } else if (args.has("inception-size")) {
    throw Error("--inception-size goes with --inception");
  }
}

std::string fid_summary_line(const Json& fid) {
  if (!fid.value("computed", false)) return fid.value("note", "FID skipped");
  std::ostringstream line;
  line << "FID_1 " << fid["fid_1"].get<double>() << ", FID_10 " << fid["fid_10"].get<double>()
       << ", FID_12 " << fid["fid_12"].get<double>() << " over " << fid["items"].get<int>()
       << " items";
  return line.str();
}

// Runs the selected rows with a progress bar: per row its IoU and Chamfer, or on stderr why it
// was skipped.
evaluation::RunOutcome run_rows(reconstruction::ReconstructionMethod& method,
                                const std::vector<dataset::DatasetRow>& rows,
                                const evaluation::RunSelection& selection,
                                const fs::path& items_folder, evaluation::ItemSettings& settings,
                                bool quiet) {
  const std::vector<size_t> todo =
      evaluation::rows_to_evaluate(rows, selection.shard, selection.shards, items_folder.string());
  ProgressBar bar("evaluate", int(todo.size()), quiet);
  int finished = 0;
  const auto on_item = [&](const dataset::DatasetRow& row, const Json* record,
                           const std::string* failure) {
    ++finished;
    if (failure) {
      std::cerr << "meshinv evaluate: skipped " << row.id << ": " << *failure << "\n";
      bar.update(finished);
      return;
    }
    std::ostringstream note;
    note << row.id << ": IoU " << (*record)["metrics"]["mask_iou_input"].get<double>()
         << ", Chamfer " << (*record)["metrics"]["chamfer_l2"].get<double>();
    bar.update(finished, note.str());
  };
  const fs::path root = fs::path(selection.manifest).parent_path();
  return evaluation::evaluate_rows(method, rows, todo, root.string(), items_folder.string(),
                                   settings, on_item);
}

int run_evaluation(const Arguments& args) {
  evaluation::RunSelection selection = read_selection(args);
  const fs::path output(args.require("output"));
  const bool no_prior = args.has("no-prior");
  refuse_other_method_options(args, no_prior);
  selection.camera = args.get("camera").value_or("given");
  if (selection.camera != "given" && selection.camera != "estimate") {
    throw Error("option --camera must be given or estimate, got '" + selection.camera + "'");
  }
  evaluation::ItemSettings settings;
  settings.dataset_camera = selection.camera == "given";
  settings.cancellation = cli_cancellation();
  const inversion::InversionOptions options = read_inversion_options(
      args, no_prior ? inversion::direct_fit_inversion_options() : inversion::InversionOptions());
  inversion::DirectFitOptions direct;
  if (no_prior) {
    direct = read_direct_fit_options(args, options.iterations.size());
  } else {
    settings.output.texture_size = args.get_int("texture-size", 0);
    reconstruction::validate(settings.output);
  }
  read_metric_options(args, options, settings.metrics);
  read_fid_network(args, settings.fid);
  const int grid_items = args.get_int("grid", kDefaultGridItems);
  if (grid_items < 0) throw Error("option --grid must be ≥ 0");

  const std::vector<dataset::DatasetRow> rows = evaluation::select_rows(
      dataset::read_dataset_manifest(selection.manifest), selection.split, selection.limit);
  const fs::path items_folder = output / "items";
  evaluation::check_one_method(
      items_folder.string(),
      inversion::inversion_method_name(no_prior ? inversion::InversionMethod::no_prior
                                                : inversion::InversionMethod::gan_inversion));
  std::optional<std::string> model_path;
  if (!no_prior) {
    model_path = args.has("model") ? *args.get("model") : reconstruction::default_model_path();
  }
  reconstruction::ReconstructionMethod method(model_path, options, direct);
  fs::create_directories(items_folder);

  const bool quiet = args.has("quiet");
  const auto start = Clock::now();
  const evaluation::RunOutcome outcome =
      run_rows(method, rows, selection, items_folder, settings, quiet);
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  const evaluation::DoneRows done =
      evaluation::collect_done_rows(rows, items_folder.string(), outcome.failures, grid_items);
  const Json fid = evaluation::fid_report(settings.fid ? &*settings.fid : nullptr, done.records,
                                          items_folder.string());
  const Json header = evaluation::evaluation_header(
      method, selection, settings, fid,
      {rows.size(), done.pending, outcome.evaluated, outcome.failures.size(), seconds});
  evaluation::write_evaluation_report(
      output.string(), evaluation::evaluation_report_json(header, done.records, done.skipped),
      done.grid);
  if (!quiet) {
    std::cout << "evaluated " << outcome.evaluated << " items (" << done.records.size()
              << " done in all, " << done.skipped.size() << " skipped, " << done.pending
              << " pending); " << fid_summary_line(fid) << "\n"
              << "wrote " << (output / "report.md").string() << "\n";
  }
  return done.records.empty() && !rows.empty() ? 1 : 0;
}

}  // namespace

int run_evaluate_command(int argc, char** argv) {
  if (argc >= 3 && std::string(argv[2]) == "compare") {
    return run_evaluate_compare(argc, argv, kUsage);
  }
  if (argc >= 3 && std::string(argv[2]) == "sensitivity") {
    return run_evaluate_sensitivity(argc, argv, kUsage);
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
