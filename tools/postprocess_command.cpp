// meshinv postprocess: weld, check and optionally subdivide a textured mesh, keeping its texture.
#include <iostream>

#include "geometry/error.h"
#include "geometry/postprocess/postprocess.h"
#include "geometry/postprocess/postprocess_file.h"
#include "geometry/postprocess/postprocess_summary.h"
#include "tools/arguments.h"
#include "tools/commands.h"

namespace meshinv::cli {
namespace {

const std::vector<OptionSpec> kOptions = {
    {"output", true, "output mesh: out.obj (+ .mtl + .png) or out.ply (+ .png)"},
    {"subdivide", true, "subdivision levels (default 0)"},
    {"scheme", true, "subdivision scheme: loop (default, x4 faces per level) or sqrt3 (x3)"},
    {"no-weld", false, "keep vertices as they are (default: weld coincident ones and orient)"},
    {"texture", true, "texture image (default: the one the mesh file names)"},
    {"report", true, "also write the checks and what was changed as JSON to this file"},
    {"help", false, "show this help"},
};

constexpr char kUsage[] =
    "usage: meshinv postprocess IN.obj|IN.ply -o OUT.obj|OUT.ply [--subdivide N] "
    "[--scheme loop|sqrt3] [--report r.json]\n";

}  // namespace

int run_postprocess_command(int argc, char** argv) {
  const Arguments args(argc, argv, 2, kOptions);
  if (printed_help(args, kUsage, kOptions)) return 0;
  if (args.positionals().size() != 1)
    throw Error(std::string("expected one input mesh\n") + kUsage);
  const std::string input = args.positionals()[0];
  const std::string output = args.require("output");
  postprocess::PostprocessOptions options;
  options.weld = !args.has("no-weld");
  options.subdivision_levels = args.get_int("subdivide", 0, 0, postprocess::kMaxSubdivisionLevels);
  options.scheme = args.get_parsed("scheme", postprocess::parse_subdivision_scheme, options.scheme);

  const postprocess::PostprocessReport report = postprocess::postprocess_file(
      {input, output, args.get("texture"), args.get("report")}, options);
  std::cout << "wrote " << output << "\n";
  std::cout << postprocess::postprocess_summary(report);
  for (const std::string& warning : report.warnings) {
    std::cerr << "meshinv postprocess: warning: " << warning << "\n";
  }
  return 0;
}

}  // namespace meshinv::cli
