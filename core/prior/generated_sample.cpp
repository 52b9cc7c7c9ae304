#include "core/prior/generated_sample.h"

#include <filesystem>

#include "geometry/atomic_output.h"
#include "geometry/error.h"
#include "geometry/mesh_io.h"
#include "geometry/mesh_map_decoder.h"
#include "geometry/npy.h"
#include "geometry/output_folder.h"
#include "geometry/template_sphere.h"
#include "geometry/texture_image.h"

namespace meshinv::prior {

GeneratedSample generate_sample(Generator& generator, const nn::Tensor& z,
                                const std::vector<int64_t>& classes, int template_rings,
                                const std::string& model_path, const std::string& code) {
  const Mesh sphere = make_template_sphere(template_rings);
  const GeneratorOutput& out = generator.forward(z, classes);
  if (!out.mesh_map.flat().allFinite() || !out.texture.flat().allFinite()) {
    throw file_error(model_path, "the generator's output is not finite for " + code +
                                     " (the model's weights overflow)");
  }
  const nn::Tensor& maps = out.mesh_map;
  PlanarMap mesh_map(maps.c(), maps.h(), maps.w());
  mesh_map.values = maps.flat();
  const MeshMapDecoder decoder(sphere, maps.w(), maps.h());
  const MatrixX3fR vertices = decoder.vertices(mesh_map);
  GeneratedSample sample{sphere, out, z};
  for (const auto vertex : sample.mesh.vertices()) {
    const auto p = vertices.row(vertex.idx());
    sample.mesh.set_point(vertex, Mesh::Point(p[0], p[1], p[2]));
  }
  return sample;
}

void write_generated_sample(const std::string& output, const GeneratedSample& sample) {
  const nn::Tensor& texture_tensor = sample.output.texture;
  PlanarMap texture(texture_tensor.c(), texture_tensor.h(), texture_tensor.w());
  texture.values = texture_tensor.flat();
  const nn::Tensor& maps = sample.output.mesh_map;
  const nn::Tensor& z = sample.z;
  OutputFolder folder(output);
  const std::string prefix = std::filesystem::path(output).string() + "/";
  StagedOutput staged;
  write_textured_mesh(staged, prefix + "sample.obj", sample.mesh, image_from_texture(texture));
  write_npy(staged, prefix + "mesh_map.npy",
            {{1, size_t(maps.c()), size_t(maps.h()), size_t(maps.w())},
             std::vector<float>(maps.data(), maps.data() + maps.size())});
  write_npy(staged, prefix + "z.npy",
            {{1, size_t(z.size())}, std::vector<float>(z.data(), z.data() + z.size())});
  staged.commit();
  folder.keep();
}

}  // namespace meshinv::prior
