// `meshinv reconstruct join OUT`: the batch report of a list run as shards (--shard i/N, a Slurm
// array), from their records in OUT/shards/ (core/reconstruction/batch_join.h).
#include <iostream>

#include "core/reconstruction/batch_join.h"
#include "geometry/error.h"
#include "tools/arguments.h"
#include "tools/commands.h"

namespace meshinv::cli {
namespace {

const std::vector<OptionSpec> kJoinOptions = {
    {"allow-missing", false, "join without the shards that have not reported (items pending)"},
    {"help", false, "show this help"},
};

}  // namespace

int run_reconstruct_join(int argc, char** argv, const char* usage) {
  const Arguments args(argc, argv, 3, kJoinOptions);
  if (printed_help(args, usage, kJoinOptions)) return 0;
  if (args.positionals().size() != 1) {
    throw Error(std::string("give the output folder of the shards, OUT/\n") + usage);
  }
  const reconstruction::JoinedBatch joined =
      reconstruction::join_batch(args.positionals()[0], args.has("allow-missing"));
  for (const scaleout::Shard& shard : joined.missing) {
    std::cerr << "meshinv reconstruct: warning: shard " << shard.name()
              << " has not reported: its items are pending\n";
  }
  const nlohmann::ordered_json& summary = joined.report["summary"];
  std::cout << "joined " << joined.report["shards"]["reported"].size() << " of "
            << joined.report["shards"]["count"] << " shards: " << summary["done"] << " done, "
            << summary["failed"] << " failed, " << summary["pending"] << " pending; wrote "
            << joined.report_path.string() << "\n";
  return 0;
}

}  // namespace meshinv::cli
