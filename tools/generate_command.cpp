// meshinv generate: one textured mesh from the generator, for a given or sampled latent code, or
// a sample grid of several codes (the picture `meshinv train` writes at its checkpoints).
#include <iostream>

#include "core/prior/class_rule.h"
#include "core/prior/generated_sample.h"
#include "core/prior/generator_file.h"
#include "core/prior/latent_file.h"
#include "core/prior/latent_sampling.h"
#include "core/prior/template_rings.h"
#include "core/train/sample_grid_file.h"
#include "geometry/error.h"
#include "tools/arguments.h"
#include "tools/commands.h"

namespace meshinv::cli {
namespace {

const std::vector<OptionSpec> kOptions = {
    {"model", true, "generator model (.safetensors, from tools/convert_checkpoint.py)"},
    {"z", true, "latent code: .npy of latent_dim float32 values (shape (D,) or (1, D))"},
    {"seed", true, "sample z ~ N(0, I) with this seed instead of --z"},
    {"truncation", true, "with --seed: redraw components with |z_i| > σ (CUB class models: 0.25)"},
    {"class", true, "class index (required for a class-conditional model)"},
    {"grid", true, "with --seed: grid.png of N codes (texture + 4 views each; classes cycle)"},
    {"rings", true, "template rings for the mesh: 16 (CUB) or 31 (cars); default: the model's"},
    {"output", true, "output folder: sample.obj/.mtl/.png, mesh_map.npy, z.npy (or grid.png)"},
    {"help", false, "show this help"},
};

constexpr char kUsage[] =
    "usage: meshinv generate --model M (--z z.npy | --seed S [--truncation σ]) [--class K] -o D\n"
    "       meshinv generate --model M --seed S --grid N [--truncation σ] -o out/\n";

int write_grid(const Arguments& args, prior::Generator& generator, const std::string& output,
               std::optional<float> truncation) {
  if (!args.has("seed") || args.has("z")) {
    throw Error("--grid needs --seed (the codes are drawn from it), not --z");
  }
  if (args.has("class")) throw Error("--grid cycles through the classes: --class does not apply");
  train::SampleGridOptions grid;
  grid.samples = args.get_int("grid", 4, 1, train::kMaxGridSamples);
  grid.seed = args.get_seed("seed", 0);
  grid.truncation = truncation;
  const int rings = args.get_int("rings", generator.config().template_rings);
  const std::string path = train::write_sample_grid_file(
      output, generator, prior::checked_template_rings(rings, "option --rings"), grid);
  std::cout << "wrote " << path << " (" << grid.samples << " codes)\n";
  return 0;
}

// The class rule of every front end (core/prior/class_rule.h).
std::vector<int64_t> class_option(const Arguments& args, const prior::GeneratorConfig& config) {
  std::optional<std::int64_t> requested;
  if (args.has("class")) requested = args.get_int("class", 0);
  const std::optional<std::int64_t> k =
      prior::resolve_class(config.class_count, requested, "--class");
  return k ? std::vector<int64_t>{*k} : std::vector<int64_t>{};
}

}  // namespace

int run_generate_command(int argc, char** argv) {
  const Arguments args(argc, argv, 2, kOptions);
  if (printed_help(args, kUsage, kOptions)) return 0;
  const std::string model_path = args.require("model");
  const std::string output = args.require("output");
  if (args.has("truncation") && !args.has("seed")) throw Error("--truncation needs --seed");
  auto generator = prior::load_generator(model_path);
  const prior::GeneratorConfig& config = generator->config();
  const std::optional<float> truncation = args.get_number("truncation");
  if (args.has("grid")) return write_grid(args, *generator, output, truncation);
  if (args.has("z") == args.has("seed")) throw Error("give exactly one of --z and --seed");
  const std::vector<int64_t> classes = class_option(args, config);
  const std::string code =
      args.has("z") ? "the code " + *args.get("z") : "the code of --seed " + *args.get("seed");
  const nn::Tensor z = args.has("z") ? prior::read_latent_file(*args.get("z"), config.latent_dim)
                                     : prior::sample_latent(1, config.latent_dim,
                                                            args.get_seed("seed", 0), truncation);
  const int rings =
      prior::checked_template_rings(args.get_int("rings", config.template_rings), "option --rings");
  const prior::GeneratedSample sample =
      prior::generate_sample(*generator, z, classes, rings, model_path, code);
  prior::write_generated_sample(output, sample);
  std::cout << "wrote " << output << "/sample.obj (" << sample.mesh.n_vertices() << " vertices, "
            << sample.output.texture.h() << "² texture), mesh_map.npy, z.npy\n";
  return 0;
}

}  // namespace meshinv::cli
