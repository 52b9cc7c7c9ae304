// `meshinv evaluate compare A/ B/`: two finished evaluation folders (their report.json) side by
// side, as markdown (core/evaluation/evaluation_comparison.h).
#include <fstream>
#include <iostream>

#include "core/evaluation/evaluation_comparison.h"
#include "geometry/atomic_output.h"
#include "geometry/error.h"
#include "tools/arguments.h"
#include "tools/commands.h"

namespace meshinv::cli {
namespace {

const std::vector<OptionSpec> kCompareOptions = {
    {"output", true, "the markdown file to write (default: print it)"},
    {"help", false, "show this help"},
};

}  // namespace

int run_evaluate_compare(int argc, char** argv, const char* usage) {
  const Arguments args(argc, argv, 3, kCompareOptions);
  if (printed_help(args, usage, kCompareOptions)) return 0;
  if (args.positionals().size() != 2) {
    throw Error(std::string("give two evaluation folders A/ B/\n") + usage);
  }
  const auto first = evaluation::LabelledReport::of_folder(args.positionals()[0]);
  const auto second = evaluation::LabelledReport::of_folder(args.positionals()[1]);
  const std::string md = evaluation::evaluation_comparison_markdown(first, second);
  if (const auto output = args.get("output")) {
    StagedOutput file;
    std::ofstream(file.stage(*output)) << md;
    file.commit();
  } else {
    std::cout << md;
  }
  return 0;
}

}  // namespace meshinv::cli
