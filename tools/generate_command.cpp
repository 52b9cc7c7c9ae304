// meshinv generate: one textured mesh from the generator, for a given or sampled latent code, or
// a sample grid of several codes (the picture `meshinv train` writes at its checkpoints).
#include <cmath>
#include <filesystem>
#include <iostream>

#include "core/prior/generator_file.h"
#include "core/prior/latent_sampling.h"
#include "core/train/sample_grid.h"
#include "geometry/atomic_output.h"
#include "geometry/error.h"
#include "geometry/image_io.h"
#include "geometry/mesh_io.h"
#include "geometry/mesh_map_decoder.h"
#include "geometry/npy.h"
#include "geometry/output_folder.h"
#include "geometry/template_sphere.h"
#include "geometry/texture_image.h"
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
    {"grid", true,
     "with --seed: a sample grid of N codes instead of one mesh (grid.png: texture and four "
     "upright views per code; classes cycle); train's grids are --seed 2022 --truncation 0.75"},
    {"rings", true, "template rings for the mesh: 16 (CUB) or 31 (cars); default: the model's"},
    {"output", true,
     "output folder: sample.obj/.mtl/.png (mesh + texture), mesh_map.npy, z.npy; with --grid: "
     "grid.png"},
    {"help", false, "show this help"},
};

// Codes are drawn from N(0, I): a component a thousand σ out is no code of the prior, and far
// beyond it the network's activations overflow (z = 1e30 gave an all-NaN mesh).
constexpr float kMaxLatentMagnitude = 1e3f;
// Each code is one 128-pixel row of the grid picture; 64 rows make 8192 pixels, render's bound.
constexpr int kMaxGridSamples = 64;

nn::Tensor read_latent(const std::string& path, int dim) {
  const NpyArray<float> array = read_npy_float32(path);
  const bool vector = array.shape.size() == 1 && array.shape[0] == size_t(dim);
  const bool row = array.shape.size() == 2 && array.shape[0] == 1 && array.shape[1] == size_t(dim);
  if (!vector && !row) {
    throw file_error(path, "latent code must have shape (" + std::to_string(dim) + ",) or (1, " +
                               std::to_string(dim) + ") for this model");
  }
  nn::Tensor z(1, dim);
  for (int i = 0; i < dim; ++i) {
    const float value = array.values[size_t(i)];
    if (!std::isfinite(value)) throw file_error(path, "latent code is not finite");
    if (std::abs(value) > kMaxLatentMagnitude) {
      throw file_error(path, "latent code component " + std::to_string(i) +
                                 " is outside [-1000, 1000] (codes are drawn from N(0, I))");
    }
    z.data()[i] = value;
  }
  return z;
}

// The template the mesh maps deform: models and the no-prior baseline know only these two.
int rings_option(const Arguments& args, int model_rings) {
  const int rings = args.get_int("rings", model_rings);
  if (rings != prior::kCubTemplateRings && rings != prior::kCarTemplateRings) {
    throw Error("option --rings must be 16 (CUB) or 31 (cars), got " + std::to_string(rings));
  }
  return rings;
}

// Finite weights can still overflow inside the network (fc weights of 3e38): a NaN mesh is no
// sample, so it is refused rather than written.
void require_finite(const prior::GeneratorOutput& out, const std::string& model_path,
                    const std::string& code) {
  if (!out.mesh_map.flat().allFinite() || !out.texture.flat().allFinite()) {
    throw file_error(model_path, "the generator's output is not finite for " + code +
                                     " (the model's weights overflow)");
  }
}

int write_grid(const Arguments& args, prior::Generator& generator, const std::string& output,
               std::optional<float> truncation) {
  if (!args.has("seed") || args.has("z")) {
    throw Error("--grid needs --seed (the codes are drawn from it), not --z");
  }
  if (args.has("class")) throw Error("--grid cycles through the classes: --class does not apply");
  train::SampleGridOptions grid;
  grid.samples = args.get_int("grid", 4);
  if (grid.samples < 1) throw Error("option --grid must be at least 1");
  if (grid.samples > kMaxGridSamples) {
    throw Error("option --grid must be at most " + std::to_string(kMaxGridSamples) + ", got " +
                std::to_string(grid.samples));
  }
  grid.seed = args.get_seed("seed", 0);
  grid.truncation = truncation;
  const Mesh sphere = make_template_sphere(rings_option(args, generator.config().template_rings));
  OutputFolder folder(output);
  const std::string path = (std::filesystem::path(output) / "grid.png").string();
  write_image(path, train::sample_grid(generator, sphere, grid));
  folder.keep();
  std::cout << "wrote " << path << " (" << grid.samples << " codes)\n";
  return 0;
}

std::vector<int64_t> class_option(const Arguments& args, const prior::GeneratorConfig& config) {
  if (config.class_count == 0) {
    if (args.has("class")) throw Error("the model is unconditional: --class does not apply");
    return {};
  }
  if (!args.has("class")) {
    throw Error("the model is class-conditional: give --class in [0, " +
                std::to_string(config.class_count) + ")");
  }
  const int k = args.get_int("class", 0);
  if (k < 0 || k >= config.class_count) {
    throw Error("option --class must be in [0, " + std::to_string(config.class_count) + "), got " +
                std::to_string(k));
  }
  return {k};
}

// sample.obj/.mtl/.png, mesh_map.npy and z.npy, all of them or none.
void write_sample(const std::string& output, const Mesh& mesh, const prior::GeneratorOutput& out,
                  const nn::Tensor& z) {
  PlanarMap texture(out.texture.c(), out.texture.h(), out.texture.w());
  texture.values = out.texture.flat();
  const nn::Tensor& maps = out.mesh_map;
  OutputFolder folder(output);
  const std::string prefix = std::filesystem::path(output).string() + "/";
  StagedOutput staged;
  write_textured_mesh(staged, prefix + "sample.obj", mesh, image_from_texture(texture));
  write_npy(staged, prefix + "mesh_map.npy",
            {{1, size_t(maps.c()), size_t(maps.h()), size_t(maps.w())},
             std::vector<float>(maps.data(), maps.data() + maps.size())});
  write_npy(staged, prefix + "z.npy",
            {{1, size_t(z.size())}, std::vector<float>(z.data(), z.data() + z.size())});
  staged.commit();
  folder.keep();
}

}  // namespace

int run_generate_command(int argc, char** argv) {
  const Arguments args(argc, argv, 2, kOptions);
  if (args.has("help")) {
    std::cout << "usage: meshinv generate --model M (--z z.npy | --seed S [--truncation σ]) "
                 "[--class K] -o out/\n"
                 "       meshinv generate --model M --seed S --grid N [--truncation σ] -o out/\n"
              << usage_lines(kOptions);
    return 0;
  }
  const std::string model_path = args.require("model");
  const std::string output = args.require("output");
  if (args.has("truncation") && !args.has("seed")) throw Error("--truncation needs --seed");
  auto generator = prior::load_generator(model_path);
  const prior::GeneratorConfig& config = generator->config();
  std::optional<float> truncation;
  if (const auto sigma = args.get_number("truncation")) truncation = float(*sigma);
  if (args.has("grid")) return write_grid(args, *generator, output, truncation);
  if (args.has("z") == args.has("seed")) throw Error("give exactly one of --z and --seed");
  const std::vector<int64_t> classes = class_option(args, config);
  const std::string code =
      args.has("z") ? "the code " + *args.get("z") : "the code of --seed " + *args.get("seed");
  const nn::Tensor z = args.has("z") ? read_latent(*args.get("z"), config.latent_dim)
                                     : prior::sample_latent(1, config.latent_dim,
                                                            args.get_seed("seed", 0), truncation);
  const Mesh sphere = make_template_sphere(rings_option(args, config.template_rings));

  const prior::GeneratorOutput& out = generator->forward(z, classes);
  require_finite(out, model_path, code);
  const nn::Tensor& maps = out.mesh_map;
  PlanarMap mesh_map(maps.c(), maps.h(), maps.w());
  mesh_map.values = maps.flat();
  const MeshMapDecoder decoder(sphere, maps.w(), maps.h());
  const MatrixX3fR vertices = decoder.vertices(mesh_map);
  Mesh mesh = sphere;
  for (const auto vertex : mesh.vertices()) {
    const auto p = vertices.row(vertex.idx());
    mesh.set_point(vertex, Mesh::Point(p[0], p[1], p[2]));
  }
  write_sample(output, mesh, out, z);
  std::cout << "wrote " << output << "/sample.obj (" << mesh.n_vertices() << " vertices, "
            << out.texture.h() << "² texture), mesh_map.npy, z.npy\n";
  return 0;
}

}  // namespace meshinv::cli
