// `meshinv pseudogt join pgt/`: the set's manifest, report and pictures from the records of its
// shards (`meshinv pseudogt ... --shard i/N`), made by core/pseudogt/pseudogt_join.h; this file
// parses the options and prints.
#include <omp.h>

#include <algorithm>
#include <iostream>

#include "core/pseudogt/pseudogt_join.h"
#include "geometry/error.h"
#include "tools/arguments.h"
#include "tools/commands.h"

namespace meshinv::cli {
namespace {

constexpr int kMaxThreads = 256;

const std::vector<OptionSpec> kJoinOptions = {
    {"threads", true, "threads of the shape metrics (default: all cores)"},
    {"help", false, "show this help"},
};

}  // namespace

int run_pseudogt_join(int argc, char** argv, const char* usage) {
  const Arguments args(argc, argv, 3, kJoinOptions);
  if (printed_help(args, usage, kJoinOptions)) return 0;
  if (args.positionals().size() != 1) throw Error(std::string("give one set folder\n") + usage);
  const int threads =
      args.get_int("threads", std::min(kMaxThreads, omp_get_max_threads()), 1, kMaxThreads);
  const pseudogt::JoinedSet joined = pseudogt::join_pseudogt_shards(args.positionals()[0], threads);
  const pseudogt::PseudoGtSummary& summary = joined.summary;
  for (const pseudogt::AssetShapeMetrics& m : summary.shapes) {
    if (!m.error.empty()) std::cerr << "shape metrics of " << m.asset << ": " << m.error << "\n";
  }
  if (!summary.shapes.empty()) {
    std::cout << "pseudogt shapes: " << summary.shape_assets << " assets, mean Chamfer-L2 "
              << summary.mean_chamfer_l2 << "\n";
  }
  std::cout << "pseudogt join: " << joined.shards << " shards, " << summary.ok << " ok ("
            << summary.resumed << " kept from an earlier run), " << summary.skipped
            << " skipped; mean fit IoU " << summary.mean_fit_iou << "; longest shard "
            << joined.wall_seconds << " s\n";
  // The unsharded run's rule: items were attempted and none was made.
  if (summary.ok == 0 && joined.items > 0) {
    std::cerr << "meshinv pseudogt join: error: no item could be made (see the shards' reasons)\n";
    return 1;
  }
  return 0;
}

}  // namespace meshinv::cli
