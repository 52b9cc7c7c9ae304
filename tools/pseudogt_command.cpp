// meshinv pseudogt: the pseudo-ground-truth set of a rendered dataset (method-reference §7,
// docs/pseudogt.md), built by core/pseudogt (pseudogt_builder.h, pseudogt_summary.h); this file
// parses the options, shows progress and prints. Its subcommand join has a file of its own.
#include <omp.h>

#include <iostream>
#include <vector>

#include "core/dataset/split.h"
#include "core/prior/template_rings.h"
#include "core/pseudogt/asset_shards.h"
#include "core/pseudogt/pseudogt_builder.h"
#include "core/pseudogt/pseudogt_inputs.h"
#include "core/pseudogt/pseudogt_summary.h"
#include "geometry/error.h"
#include "geometry/template_sphere.h"
#include "tools/arguments.h"
#include "tools/cancellation_signals.h"
#include "tools/commands.h"
#include "tools/progress_bar.h"

namespace meshinv::cli {
namespace {

const std::vector<OptionSpec> kOptions = {
    {"output", true, "output folder of the pseudo-GT set (created; finished items are kept)"},
    {"resolution", true, "texture side in texels (default 512; 128 for small models)"},
    {"split", true, "which dataset split: train (default), val or all"},
    {"fit-iterations", true, "Adam iterations of the mesh fit (300 per-asset, 150 per-view)"},
    {"fit-rate", true, "Adam learning rate of the mesh fit (default 0.01)"},
    {"fit-smoothness", true, "weight of the smoothness term of the mesh fit (default 0.005)"},
    {"fit-size", true, "crop size the mesh fit renders at (default 128)"},
    {"template-rings", true, "template sphere: 16 (CUB, default) or 31 (cars) rings"},
    {"shape-fit", true, "per-asset (default: one mesh fitted to all its pictures) or per-view"},
    {"fit-views", true, "per-asset: views per Adam step of the mesh fit (default 8)"},
    {"seed", true, "per-asset: seed of the views drawn per step (default 1)"},
    {"shape-metrics", false, "Chamfer-L2 and F-score of the meshes against gt_mesh (shapes.png)"},
    {"threads", true, "items processed in parallel (default: all cores)"},
    {"shard", true,
     "run only the assets a with a mod N = i (i/N, or slurm); `pseudogt join` makes the set"},
    {"compare-visibility", false,
     "also the reference's gradient visibility (1024²), and the agreement"},
    {"sheet-items", true, "items on the contact sheet (default 16)"},
    {"quiet", false, "no progress bar"},
    {"help", false, "show this help"},
};

constexpr char kUsage[] =
    "usage: meshinv pseudogt MANIFEST.csv -o pgt/ [--resolution 512] [--split train]\n"
    "       [--shape-fit per-asset|per-view] [--fit-iterations N] [--threads N]\n"
    "       [--compare-visibility] [--shape-metrics] [--shard i/N|slurm]\n"
    "       meshinv pseudogt join pgt/ [--threads N]\n";

// Per-asset fits draw fit-views views per step, so one iteration costs that many per-view ones;
// more iterations than a per-view fit settle the shared outline (docs/pseudogt.md).
constexpr int kPerAssetIterations = 300;
// The fit renders fit-size² pictures per view and step: beyond this it runs out of memory
// instead of fitting better.
constexpr int kMaxFitSize = 1024;
constexpr int kMaxThreads = 256;

pseudogt::MeshFitOptions read_fit_options(const Arguments& args, pseudogt::ShapeFit shape_fit) {
  pseudogt::MeshFitOptions fit;
  fit.iterations = args.get_int(
      "fit-iterations",
      shape_fit == pseudogt::ShapeFit::per_asset ? kPerAssetIterations : fit.iterations, 0);
  fit.fit_size = args.get_int("fit-size", fit.fit_size, 16, kMaxFitSize);
  fit.learning_rate = float(args.get_number("fit-rate", fit.learning_rate, 1e-12, 1e12));
  fit.smoothness_weight = args.get_number("fit-smoothness", fit.smoothness_weight, 0, 1e12);
  fit.views_per_step = args.get_int("fit-views", fit.views_per_step, 1);
  fit.seed = args.get_seed("seed", fit.seed);
  fit.threads = 1;  // parallel over items or assets instead
  return fit;
}

pseudogt::PseudoGtSettings read_settings(const Arguments& args, pseudogt::SummaryOptions& summary) {
  pseudogt::PseudoGtSettings s;
  s.output = args.require("output");
  s.resolution = args.get_int("resolution", 512, 8, 4096);
  summary.split = dataset::parse_split(args.get("split").value_or("train"));
  s.shape_fit = pseudogt::parse_shape_fit(args.get("shape-fit").value_or("per-asset"));
  s.fit = read_fit_options(args, s.shape_fit);
  summary.template_rings =
      prior::checked_template_rings(args.get_int("template-rings", 16), "option --template-rings");
  s.template_mesh = make_template_sphere(summary.template_rings);
  s.compare_visibility = args.has("compare-visibility");
  s.cancellation = cli_cancellation();
  summary.shape_metrics = args.has("shape-metrics");
  summary.threads =
      args.get_int("threads", std::min(kMaxThreads, omp_get_max_threads()), 1, kMaxThreads);
  summary.sheet_items = std::max(0, args.get_int("sheet-items", 16));
  return s;
}

}  // namespace

int run_pseudogt_command(int argc, char** argv) {
  if (argc >= 3 && std::string(argv[2]) == "join") return run_pseudogt_join(argc, argv, kUsage);
  const Arguments args(argc, argv, 2, kOptions);
  if (printed_help(args, kUsage, kOptions)) return 0;
  if (args.positionals().size() != 1) throw Error(std::string("give one MANIFEST\n") + kUsage);
  pseudogt::SummaryOptions options;
  options.manifest = args.positionals()[0];
  const pseudogt::PseudoGtSettings s = read_settings(args, options);
  if (args.has("shard")) options.shard = args.get_shard();
  std::vector<pseudogt::PseudoGtInput> inputs =
      pseudogt::read_pseudogt_inputs(options.manifest, options.split);
  if (options.shard) inputs = pseudogt::shard_inputs(inputs, *options.shard);
  std::filesystem::create_directories(s.output / "items");

  ProgressBar progress("pseudogt", int(inputs.size()), args.has("quiet"));
  int done = 0, made = 0;
  const pseudogt::PseudoGtBuild build = pseudogt::build_pseudogt_items(
      s, inputs, options.threads,
      [&](const std::vector<size_t>& finished, const std::vector<pseudogt::ItemOutcome>& outcomes) {
        for (const size_t i : finished) {
          ++done;
          made += outcomes[i].ok ? 1 : 0;
          if (outcomes[i].ok) continue;
          std::cerr << "\rskipped " << inputs[i].id << " (row " << inputs[i].row
                    << "): " << outcomes[i].reason << "\n";
        }
        progress.update(done,
                        std::to_string(made) + " ok  " + std::to_string(done - made) + " skipped");
      });
  const pseudogt::PseudoGtSummary summary =
      pseudogt::write_pseudogt_summary(s, inputs, build, options);
  for (const pseudogt::AssetShapeMetrics& m : summary.shapes) {
    if (!m.error.empty()) std::cerr << "shape metrics of " << m.asset << ": " << m.error << "\n";
  }
  if (options.shape_metrics) {
    std::cout << "pseudogt shapes: " << summary.shape_assets << " assets, mean Chamfer-L2 "
              << summary.mean_chamfer_l2 << "\n";
  }
  std::cout << "pseudogt" << (options.shard ? " shard " + options.shard->name() : "") << ": "
            << summary.ok << " ok (" << summary.resumed << " kept from an earlier run), "
            << summary.skipped << " skipped; mean fit IoU " << summary.mean_fit_iou << "; "
            << build.wall_seconds << " s\n";
  if (options.shard) {
    std::cout << "when every shard is done: meshinv pseudogt join " << s.output.string() << "\n";
  }
  // Something was attempted and nothing came of it: a failure (a rerun of a finished set keeps
  // its items as ok). A shard whose rows the dataset skipped attempted nothing: the join judges
  // the set.
  if (summary.ok == 0 && (options.shard ? build.attempted > 0 : !inputs.empty())) {
    std::cerr << "meshinv pseudogt: error: no item could be made (see the skipped reasons)\n";
    return 1;
  }
  return 0;
}

}  // namespace meshinv::cli
