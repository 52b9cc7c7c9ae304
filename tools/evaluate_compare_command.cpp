// `meshinv evaluate compare A/ B/`: two finished evaluation folders (their report.json) side by
// side, as markdown (core/evaluation/evaluation_comparison.h).
#include <filesystem>
#include <fstream>
#include <iostream>

#include "core/evaluation/evaluation_comparison.h"
#include "core/evaluation/item_record.h"
#include "geometry/atomic_output.h"
#include "geometry/error.h"
#include "tools/arguments.h"
#include "tools/evaluate_subcommands.h"

namespace meshinv::cli {
namespace {

const std::vector<OptionSpec> kCompareOptions = {
    {"output", true, "the markdown file to write (default: print it)"},
    {"help", false, "show this help"},
};

}  // namespace

int run_evaluate_compare(int argc, char** argv, const char* usage) {
  const Arguments args(argc, argv, 3, kCompareOptions);
  if (args.has("help")) {
    std::cout << usage << usage_lines(kCompareOptions);
    return 0;
  }
  if (args.positionals().size() != 2) {
    throw Error(std::string("give two evaluation folders A/ B/\n") + usage);
  }
  std::vector<evaluation::LabelledReport> reports;
  for (const std::string& folder : args.positionals()) {
    const std::filesystem::path path = std::filesystem::path(folder) / "report.json";
    if (!std::filesystem::exists(path)) {
      throw file_error(path.string(), "does not exist (not an evaluation?)");
    }
    reports.push_back({folder, evaluation::read_json_object(path.string())});
  }
  const std::string md = evaluation::evaluation_comparison_markdown(reports[0], reports[1]);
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
