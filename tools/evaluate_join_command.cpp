// `meshinv evaluate join OUT/`: the report of a sharded evaluation over every shard's items
// (core/evaluation/evaluation_shards.h), once its `--shard i/N` runs (e.g. a Slurm array's
// tasks) are done.
#include <iostream>

#include "core/evaluation/evaluation_shards.h"
#include "geometry/error.h"
#include "tools/arguments.h"
#include "tools/commands.h"

namespace meshinv::cli {
namespace {

constexpr int kDefaultGridItems = 8;  // as evaluate's --grid

const std::vector<OptionSpec> kJoinOptions = {
    {"grid", true, "items in grid.png (default 8)"},
    {"allow-missing", false, "join without some shards' records: their rows are pending"},
    {"help", false, "show this help"},
};

}  // namespace

int run_evaluate_join(int argc, char** argv, const char* usage) {
  const Arguments args(argc, argv, 3, kJoinOptions);
  if (printed_help(args, usage, kJoinOptions)) return 0;
  if (args.positionals().size() != 1) {
    throw Error(std::string("give the sharded evaluation's folder OUT/\n") + usage);
  }
  const std::string output = args.positionals()[0];
  const evaluation::JoinedEvaluation joined = evaluation::join_evaluation_shards(
      output, args.get_int("grid", kDefaultGridItems, 0), args.has("allow-missing"));
  for (const scaleout::Shard& shard : joined.missing) {
    std::cerr << "meshinv evaluate join: warning: shard " << shard.name()
              << " has no record: its rows are pending\n";
  }
  std::cout << "joined " << joined.shards.size() << " shard(s): " << joined.done.records.size()
            << " items done, " << joined.done.skipped.size() << " skipped, " << joined.done.pending
            << " pending; " << evaluation::fid_summary_line(joined.report["fid"]) << "\nwrote "
            << output << "/report.md\n";
  return joined.done.records.empty() ? 1 : 0;
}

}  // namespace meshinv::cli
