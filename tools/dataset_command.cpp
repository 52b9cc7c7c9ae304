// meshinv dataset render: a category dataset from real 3D assets (docs/datasets.md), run by
// core/dataset/dataset_run.h; this file parses the options, shows progress and prints.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <thread>

#include "core/dataset/dataset_run.h"
#include "core/dataset/split.h"
#include "geometry/assets/asset_table.h"
#include "geometry/error.h"
#include "tools/arguments.h"
#include "tools/cancellation_signals.h"
#include "tools/commands.h"
#include "tools/progress_bar.h"

namespace meshinv::cli {
namespace {

namespace fs = std::filesystem;

const std::vector<OptionSpec> kOptions = {
    {"output", true, "output folder (created; a finished item in it is kept: resumable)"},
    {"views", true, "random views per asset"},
    {"size", true, "picture side in pixels (default 256)"},
    {"seed", true, "random seed (default 0)"},
    {"backgrounds", true, "plain | photos | mixed (default mixed)"},
    {"split", true, "train | val | all (default all)"},
    {"table", true, "asset table (default: ASSETS_DIR/cars.csv, else samples/datasets/cars.csv)"},
    {"photos", true, "folder of background photos (default ASSETS_DIR/backgrounds)"},
    {"threads", true, "render threads (default: all cores)"},
    {"quiet", false, "no progress bar"},
    {"help", false, "show this help"},
};

constexpr char kUsage[] =
    "usage: meshinv dataset render ASSETS_DIR -o OUT --views N [--size 256] [--seed S]\n"
    "       [--backgrounds plain|photos|mixed] [--split train|val|all] [--table cars.csv]\n";

dataset::DatasetRunSettings read_options(const Arguments& args) {
  if (args.positionals().size() != 2)
    throw Error(std::string("expected one ASSETS_DIR\n") + kUsage);
  dataset::DatasetRunSettings o;
  o.assets = args.positionals()[1];
  if (!fs::is_directory(o.assets)) throw file_error(o.assets, "assets folder does not exist");
  o.out = args.require("output");
  if (!args.has("views")) throw Error("missing required option --views");
  o.views = args.get_int("views", 0, 1, 9999);
  o.size = args.get_int("size", 256, 16, 4096);
  // In range: a negative seed used to wrap around to another uint32 (campaign 2026-12-18).
  o.seed = uint32_t(args.get_int("seed", 0, 0));
  o.backgrounds = args.get("backgrounds").value_or("mixed");
  o.split = dataset::parse_split(args.get("split").value_or("all"));
  o.threads =
      args.get_int("threads", int(std::max(1u, std::thread::hardware_concurrency())), 1, 256);
  o.table = args.get("table").value_or(dataset::default_asset_table(o.assets));
  o.entries = read_asset_table(o.table);
  o.photos = args.get("photos").value_or((fs::path(o.assets) / "backgrounds").string());
  o.cancellation = cli_cancellation();
  return o;
}

int render_dataset(const dataset::DatasetRunSettings& settings, bool quiet) {
  std::optional<ProgressBar> bar;
  const dataset::DatasetRunCounts c = dataset::run_dataset(
      settings, {[](const std::string& what, const std::string& reason) {
                   std::cerr << "meshinv dataset: skipping " << what << ": " << reason << "\n";
                 },
                 [&](int pending) { bar.emplace("render", pending, quiet); },
                 [&](int count, double seconds) {
                   char note[48];
                   std::snprintf(note, sizeof note, "%.1f images/s",
                                 count / std::max(seconds, 1e-9));
                   bar->update(count, note);
                 }});
  std::cout << "wrote " << (settings.out / "manifest.csv").string() << ": " << c.train
            << " train + " << c.val << " val items (" << c.rendered << " rendered, " << c.resumed
            << " kept), " << c.skipped << " skipped\n";
  if (c.train + c.val == 0) {
    std::cerr << "meshinv dataset: error: no item could be rendered (see the skipped reasons)\n";
    return 1;
  }
  return 0;
}

}  // namespace

int run_dataset_command(int argc, char** argv) {
  const Arguments args(argc, argv, 2, kOptions);  // positionals: render ASSETS_DIR
  if (printed_help(args, kUsage, kOptions)) return 0;
  if (args.positionals().empty() || args.positionals()[0] != "render") {
    throw Error(std::string("expected a subcommand: dataset render\n") + kUsage);
  }
  return render_dataset(read_options(args), args.has("quiet"));
}

}  // namespace meshinv::cli
