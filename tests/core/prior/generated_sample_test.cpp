#include "core/prior/generated_sample.h"

#include <doctest/doctest.h>

#include <filesystem>

#include "core/nn/state_dict.h"
#include "geometry/error.h"
#include "geometry/mesh_io.h"
#include "geometry/npy.h"
#include "geometry/template_sphere.h"
#include "tests/core/prior/small_generator_config.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::prior;

namespace {

GeneratorConfig small_config() { return test::small_generator_config(0); }

}  // namespace

TEST_CASE("a generated sample deforms the template and is written as all its files") {
  Generator generator(small_config());
  generator.initialize_weights(7);
  nn::Tensor z(1, 6);
  z.flat().setConstant(0.3f);
  const GeneratedSample sample = generate_sample(generator, z, {}, 16, "model.safetensors", "z");
  const Mesh sphere = make_template_sphere(16);
  REQUIRE(sample.mesh.n_vertices() == sphere.n_vertices());
  CHECK(sample.mesh.n_faces() == sphere.n_faces());
  CHECK(sample.z.flat() == z.flat());
  CHECK(sample.output.texture.h() == 128);

  test::ScratchFolder folder;
  const std::string output = folder.file("out");
  write_generated_sample(output, sample);
  for (const char* name : {"sample.obj", "sample.mtl", "sample.png", "mesh_map.npy", "z.npy"}) {
    CHECK(std::filesystem::exists(std::filesystem::path(output) / name));
  }
  const NpyArray<float> maps = read_npy_float32(output + "/mesh_map.npy");
  CHECK(maps.shape == std::vector<size_t>{1, 3, 8, 8});
  CHECK(maps.values ==
        std::vector<float>(sample.output.mesh_map.data(), sample.output.mesh_map.data() + 3 * 64));
  CHECK(read_npy_float32(output + "/z.npy").shape == std::vector<size_t>{1, 6});
  const MeshFile written = read_mesh(output + "/sample.obj");
  CHECK(written.mesh.n_vertices() == sample.mesh.n_vertices());
  CHECK(written.has_wedge_uvs);
}

TEST_CASE("a generator whose output overflows gives no sample but an error naming the model") {
  Generator generator(small_config());
  generator.initialize_weights(7);
  for (const nn::StateEntry& entry : generator.state()) entry.tensor->flat().setConstant(3e38f);
  nn::Tensor z(1, 6);
  z.flat().setConstant(1.0f);
  CHECK_THROWS_WITH_AS(generate_sample(generator, z, {}, 16, "m.safetensors", "the code z.npy"),
                       "m.safetensors: the generator's output is not finite for the code z.npy "
                       "(the model's weights overflow)",
                       Error);
}
