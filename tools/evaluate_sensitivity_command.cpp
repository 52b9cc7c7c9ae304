// `meshinv evaluate sensitivity`: the Appendix C study (core/evaluation/latent_sensitivity.h,
// sensitivity_report.h).
#include <iostream>

#include "core/evaluation/latent_sensitivity.h"
#include "core/evaluation/sensitivity_report.h"
#include "core/prior/generator_file.h"
#include "core/reconstruction/default_model.h"
#include "geometry/error.h"
#include "tools/arguments.h"
#include "tools/commands.h"
#include "tools/progress_bar.h"

namespace meshinv::cli {
namespace {

const std::vector<OptionSpec> kSensitivityOptions = {
    {"model", true, "generator model (default: the bundled prior)"},
    {"output", true, "output folder (sensitivity.json, .md, .png, .svg)"},
    {"samples", true, "latent codes (default 100, as Appendix C)"},
    {"etas", true, "jitter sizes, comma-separated (default 11 log-spaced in [1e-6, 1e-1])"},
    {"seed", true, "seed of the codes, directions and surface samples (default 0)"},
    {"truncation", true, "truncate the codes at σ (default: none)"},
    {"size", true, "render side in pixels (default 256)"},
    {"surface-samples", true, "points per mesh for the 3D Chamfer (default 4000)"},
    {"threads", true, "threads (default: all)"},
    {"quiet", false, "no progress output"},
    {"help", false, "show this help"},
};

evaluation::SensitivityOptions read_sensitivity_options(const Arguments& args) {
  evaluation::SensitivityOptions options;
  options.samples = args.get_int("samples", options.samples, 1);
  options.etas = args.get_positive_numbers("etas").value_or(options.etas);
  options.seed = args.get_seed("seed", options.seed);
  if (const auto sigma = args.get_number("truncation")) options.truncation = float(*sigma);
  options.size = args.get_int("size", options.size, 16);
  options.surface_samples = args.get_int("surface-samples", options.surface_samples, 1);
  options.threads = args.get_int("threads", 0);
  return options;
}

}  // namespace

int run_evaluate_sensitivity(int argc, char** argv, const char* usage) {
  const Arguments args(argc, argv, 3, kSensitivityOptions);
  if (printed_help(args, usage, kSensitivityOptions)) return 0;
  if (!args.positionals().empty()) throw Error(std::string("unexpected arguments\n") + usage);
  const std::string output = args.require("output");
  const evaluation::SensitivityOptions options = read_sensitivity_options(args);
  const std::string model_path =
      args.has("model") ? *args.get("model") : reconstruction::default_model_path();
  auto generator = prior::load_generator(model_path);
  ProgressBar bar("sensitivity", options.samples, args.has("quiet"));
  const evaluation::SensitivityStudy study = evaluation::run_sensitivity_study(
      *generator, options, [&](int done, int) { bar.update(done); });
  const std::string md = evaluation::write_sensitivity_report(output, study, options, model_path);
  if (!args.has("quiet")) std::cout << md;
  return 0;
}

}  // namespace meshinv::cli
