// Runs a converted generator model on the z and classes of a reference folder and writes our
// outputs as .npy, for generator_parity.py to compare with what PyTorch (or the official code)
// returned. Usage:
//   generator_parity_dump MODEL.safetensors INPUT_FOLDER OUTPUT_FOLDER [TEMPLATE.obj] [bf16]
// Reads INPUT_FOLDER/z.npy (N × latent, float32) and classes.npy (N, int64); writes texture.npy,
// mesh_map.npy and, with a template, vertices.npy (the 16-ring decoding of our mesh map and of
// the folder's expected_mesh_map.npy as vertices_from_expected.npy). When the folder holds
// upstream_texture.npy and upstream_mesh_map.npy it also writes z_gradient.npy (the VJP),
// gradient_<weight>.npy (flat), and train_{texture,mesh_map,z_gradient}.npy with batch statistics.
// With `bf16` the block convolutions take bf16 products (core/nn/precision.h); it exits 77 where
// the CPU has none.
// Exits 77 (ctest's "skipped") when MODEL does not exist, e.g. the oracle is not checked out.
#include <filesystem>
#include <iostream>

#include "core/nn/precision.h"
#include "core/prior/generator_file.h"
#include "geometry/error.h"
#include "geometry/mesh_io.h"
#include "geometry/mesh_map_decoder.h"
#include "geometry/npy.h"

using namespace meshinv;

namespace {

constexpr int kSkipped = 77;

void dump(const std::string& path, const nn::Tensor& t, std::vector<size_t> shape) {
  write_npy(path, {std::move(shape), std::vector<float>(t.data(), t.data() + t.size())});
}

nn::Tensor load(const std::string& path, nn::Shape shape) {
  const NpyArray<float> array = read_npy_float32(path);
  nn::Tensor t(shape);
  if (array.values.size() != size_t(t.size())) throw file_error(path, "unexpected size");
  std::copy(array.values.begin(), array.values.end(), t.data());
  return t;
}

void dump_vertices(const std::string& path, const MeshMapDecoder& decoder, const nn::Tensor& maps) {
  std::vector<float> all;
  size_t vertex_count = 0;
  for (int b = 0; b < maps.n(); ++b) {
    PlanarMap map(maps.c(), maps.h(), maps.w());
    map.values = Eigen::Map<const Eigen::VectorXf>(maps.sample(b), maps.sample_size());
    const MatrixX3fR vertices = decoder.vertices(map);
    vertex_count = size_t(vertices.rows());
    all.insert(all.end(), vertices.data(), vertices.data() + vertices.size());
  }
  write_npy(path, {{size_t(maps.n()), vertex_count, 3}, all});
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::cerr
        << "usage: generator_parity_dump MODEL INPUT_FOLDER OUTPUT_FOLDER [TEMPLATE.obj] [bf16]\n";
    return 2;
  }
  const std::string model = argv[1], in = argv[2], out = argv[3];
  const bool bf16 = std::string(argv[argc - 1]) == "bf16";
  const char* template_path = argc > 4 && !(bf16 && argc == 5) ? argv[4] : nullptr;
  if (bf16 && !nn::bf16_products_available()) {
    std::cout << "SKIPPED: this CPU has no AVX512_BF16\n";
    return kSkipped;
  }
  if (!std::filesystem::exists(model)) {
    std::cout << "SKIPPED: " << model << " does not exist (reference data not available)\n";
    return kSkipped;
  }
  try {
    std::filesystem::create_directories(out);
    auto generator = prior::load_generator(model);
    if (bf16) generator->set_precision(nn::Precision::bf16);
    const NpyArray<float> z_array = read_npy_float32(in + "/z.npy");
    const NpyArray<int64_t> classes = read_npy_int64(in + "/classes.npy");
    const int n = int(z_array.shape.at(0)), latent = int(z_array.shape.at(1));
    const nn::Tensor z = load(in + "/z.npy", {n, latent, 1, 1});
    const prior::GeneratorOutput& output = generator->forward(z, classes.values);
    const nn::Shape t = output.texture.shape(), m = output.mesh_map.shape();
    dump(out + "/texture.npy", output.texture, {size_t(n), 3, size_t(t.h), size_t(t.w)});
    dump(out + "/mesh_map.npy", output.mesh_map, {size_t(n), 3, size_t(m.h), size_t(m.w)});
    if (template_path) {
      const MeshMapDecoder decoder(read_mesh(template_path).mesh, m.w, m.h);
      dump_vertices(out + "/vertices.npy", decoder, output.mesh_map);
      dump_vertices(out + "/vertices_from_expected.npy", decoder,
                    load(in + "/expected_mesh_map.npy", m));
    }
    if (std::filesystem::exists(in + "/upstream_texture.npy")) {
      const nn::Tensor texture_upstream = load(in + "/upstream_texture.npy", t);
      const nn::Tensor mesh_upstream = load(in + "/upstream_mesh_map.npy", m);
      nn::Tensor z_gradient;
      for (nn::Parameter* p : generator->parameters()) p->gradient.set_zero();
      generator->backward(texture_upstream, mesh_upstream, &z_gradient, true);
      dump(out + "/z_gradient.npy", z_gradient, {size_t(n), size_t(latent)});
      for (const nn::Parameter* p : generator->parameters()) {
        dump(out + "/gradient_" + p->name + ".npy", p->gradient, {size_t(p->gradient.size())});
      }
      generator->set_training(true);
      const prior::GeneratorOutput& trained = generator->forward(z, classes.values);
      dump(out + "/train_texture.npy", trained.texture, {size_t(n), 3, size_t(t.h), size_t(t.w)});
      dump(out + "/train_mesh_map.npy", trained.mesh_map, {size_t(n), 3, size_t(m.h), size_t(m.w)});
      generator->backward(texture_upstream, mesh_upstream, &z_gradient, false);
      dump(out + "/train_z_gradient.npy", z_gradient, {size_t(n), size_t(latent)});
    }
    std::cout << "wrote " << out << "\n";
  } catch (const Error& e) {
    std::cerr << "generator_parity_dump: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
