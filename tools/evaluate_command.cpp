// meshinv evaluate: reconstructions of a dataset split scored against its ground truth
// (docs/evaluation.md), run by core/evaluation/evaluation_run.h; this file parses the options,
// shows progress and prints. Its subcommands sensitivity and compare have files of their own.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <tuple>

#include "core/dataset/dataset_manifest.h"
#include "core/dataset/split.h"
#include "core/evaluation/evaluation_run.h"
#include "core/evaluation/evaluation_shards.h"
#include "core/evaluation/fid_report.h"
#include "core/evaluation/item_record.h"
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

// The method's options (tools/inversion_arguments.h) come after these.
const std::vector<OptionSpec> kOptions = {
    {"output", true, "output folder (items/<id>/, report.json, report.md, grid.png)"},
    {"split", true, "manifest rows to evaluate: val (default), train or all"},
    {"limit", true, "only the first N rows of the split (before sharding)"},
    {"shard", true, "i/N or slurm: rows k with k mod N = i, a record for `evaluate join`"},
    {"camera", true, "given (default: the dataset camera starts) or estimate (from the mask)"},
    {"mask", true, "given (default: the manifest's) or auto (segmented, as reconstruct's)"},
    {"surface-samples", true, "points per surface for Chamfer / F-score (default 10000)"},
    {"thresholds", true, "F-score thresholds, comma-separated (default 0.01,0.02,0.05)"},
    {"voxels", true, "N of the N³ grid of the 3D IoU (default 64)"},
    {"grid", true, "items in grid.png (default 8)"},
    {"inception", true, "Inception-v3 weights (convert_inception.py): adds FID_1, _10, _12"},
    {"inception-size", true, "Inception input side (default 299, the reference's)"},
    {"quiet", false, "no progress output"},
    {"help", false, "show this help"},
};
constexpr char kUsage[] =
    "usage: meshinv evaluate MANIFEST --model M -o eval/ [--split val] [--limit N] [--shard i/N]\n"
    "       [--camera given|estimate] [--threads T] [...]\n"
    "       meshinv evaluate MANIFEST --no-prior [--rings 31|16] [...] -o eval_np/\n"
    "       meshinv evaluate sensitivity --model M -o dir/ [--samples 100] [...]\n"
    "       meshinv evaluate compare A/ B/ [-o comparison.md]\n"
    "       meshinv evaluate join eval/ [--allow-missing]   # after --shard i/N runs\n";

constexpr int kDefaultGridItems = 8;  // items in grid.png

evaluation::RunSelection read_selection(const Arguments& args) {
  if (args.positionals().size() != 1) throw Error(std::string("give one MANIFEST\n") + kUsage);
  evaluation::RunSelection selection;
  selection.manifest = args.positionals()[0];
  selection.split = dataset::parse_split(args.get("split").value_or("val"));
  selection.limit = args.get_int("limit", 0, 0);
  selection.shard = args.get_shard();
  return selection;
}

void read_metric_options(const Arguments& args, const inversion::InversionOptions& options,
                         evaluation::ReconstructionMetricsOptions& metrics) {
  metrics.surface.samples = args.get_int("surface-samples", metrics::kDefaultSurfaceSamples, 1);
  metrics.surface.seed = options.seed;
  metrics.surface.thresholds =
      args.get_positive_numbers("thresholds").value_or(metrics.surface.thresholds);
  metrics.voxel_resolution = args.get_int("voxels", metrics::kDefaultVoxelResolution, 2, 1024);
  metrics.views.threads = options.threads;
}

void read_fid_network(const Arguments& args, std::optional<evaluation::FidNetwork>& fid) {
  if (const auto weights = args.get("inception")) {
    fid.emplace(evaluation::load_fid_network(
        *weights, args.get_int("inception-size", evaluation::kInceptionInputSize)));
  } else if (args.has("inception-size")) {
    throw Error("--inception-size goes with --inception");
  }
}

// Runs the selected rows with a progress bar: per row its IoU and Chamfer, or on stderr why it
// was skipped.
evaluation::RunOutcome run_rows(reconstruction::ReconstructionMethod& method,
                                const std::vector<dataset::DatasetRow>& rows,
                                const evaluation::RunSelection& selection,
                                const fs::path& items_folder, evaluation::ItemSettings& settings,
                                bool quiet) {
  const std::vector<size_t> todo =
      evaluation::rows_to_evaluate(rows, selection.shard, items_folder.string());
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
  const MethodArguments chosen = read_method_arguments(args);
  selection.camera = args.get("camera").value_or("given");
  if (selection.camera != "given" && selection.camera != "estimate") {
    throw Error("option --camera must be given or estimate, got '" + selection.camera + "'");
  }
  evaluation::ItemSettings settings;
  settings.dataset_camera = selection.camera == "given";
  selection.mask = args.get("mask").value_or("given");
  if (selection.mask != "given" && selection.mask != "auto") {
    throw Error("option --mask must be given or auto, got '" + selection.mask + "'");
  }
  settings.dataset_mask = selection.mask == "given";
  settings.cancellation = cli_cancellation();
  settings.output = chosen.output_options();
  read_metric_options(args, chosen.options, settings.metrics);
  read_fid_network(args, settings.fid);
  const int grid_items = args.get_int("grid", kDefaultGridItems, 0);

  const std::vector<dataset::DatasetRow> rows = evaluation::select_rows(
      dataset::read_dataset_manifest(selection.manifest), selection.split, selection.limit);
  const fs::path items_folder = output / "items";
  evaluation::check_one_method(items_folder.string(),
                               inversion::inversion_method_name(chosen.kind()));
  reconstruction::ReconstructionMethod method(chosen.model_path, chosen.options, chosen.direct);
  fs::create_directories(items_folder);

  const bool quiet = args.has("quiet");
  const auto start = std::chrono::steady_clock::now();
  const evaluation::RunOutcome outcome =
      run_rows(method, rows, selection, items_folder, settings, quiet);
  const evaluation::RunReport report =
      evaluation::report_evaluation(method, rows, selection, settings, outcome,
                                    seconds_since(start), output.string(), grid_items);
  const evaluation::DoneRows& done = report.done;
  if (!selection.shard.whole()) {
    std::cout << "shard " << selection.shard.name() << ": evaluated " << outcome.evaluated
              << " items, " << outcome.failures.size() << " failed; wrote "
              << evaluation::shard_record_path(output.string(), selection.shard)
              << "; when every shard is done: meshinv evaluate join " << output.string() << "\n";
    return outcome.evaluated == 0 && !outcome.failures.empty() ? 1 : 0;
  }
  if (!quiet) {
    std::cout << "evaluated " << outcome.evaluated << " items (" << done.records.size()
              << " done in all, " << done.skipped.size() << " skipped, " << done.pending
              << " pending); " << evaluation::fid_summary_line(report.fid) << "\n"
              << "wrote " << (output / "report.md").string() << "\n";
  }
  return done.records.empty() && !rows.empty() ? 1 : 0;
}

}  // namespace

int run_evaluate_command(int argc, char** argv) {
  if (argc >= 3 && std::string(argv[2]) == "compare") {
    return run_evaluate_compare(argc, argv, kUsage);
  }
  if (argc >= 3 && std::string(argv[2]) == "join") return run_evaluate_join(argc, argv, kUsage);
  if (argc >= 3 && std::string(argv[2]) == "sensitivity") {
    return run_evaluate_sensitivity(argc, argv, kUsage);
  }
  const std::vector<OptionSpec> options_table = with_inversion_options(kOptions);
  const Arguments args(argc, argv, 2, options_table);
  if (printed_help(args, kUsage, options_table)) return 0;
  return run_evaluation(args);
}

}  // namespace meshinv::cli
