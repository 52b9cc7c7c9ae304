#include "core/train/sample_grid.h"

#include <algorithm>

#include "core/dataset/random_view.h"
#include "core/prior/latent_sampling.h"
#include "core/render/turntable.h"
#include "geometry/contact_sheet.h"
#include "geometry/mesh_arrays.h"
#include "geometry/mesh_map_decoder.h"
#include "geometry/texture_image.h"

namespace meshinv::train {
namespace {

// Nearest resizing of a texture picture to size × size.
Image resized(const Image& image, int size) {
  Image out(size, size, 3);
  for (int y = 0; y < size; ++y) {
    const int sy = std::min(image.height - 1, y * image.height / size);
    for (int x = 0; x < size; ++x) {
      const int sx = std::min(image.width - 1, x * image.width / size);
      for (int c = 0; c < 3; ++c)
        out.at(x, y, c) = image.at(sx, sy, std::min(c, image.channels - 1));
    }
  }
  return out;
}

}  // namespace

std::vector<Image> sample_views(const MeshArrays& mesh, const PlanarMap& texture,
                                const render::RenderSettings& settings, int views) {
  std::vector<WeakPerspectiveCamera<float>> cameras(size_t(std::max(views, 0)));
  for (int k = 0; k < views; ++k) {
    cameras[size_t(k)].scale = render::kTurntableScale;
    cameras[size_t(k)].quaternion =
        dataset::view_quaternion(360.0f * float(k) / float(views), kSampleViewElevationDegrees);
  }
  return render::render_centred_views(mesh, texture, settings, cameras);
}

Image sample_grid(prior::Generator& generator, const Mesh& template_mesh,
                  const SampleGridOptions& options) {
  const prior::GeneratorConfig& config = generator.config();
  const nn::Tensor z =
      prior::sample_latent(options.samples, config.latent_dim, options.seed, options.truncation);
  std::vector<int64_t> classes;
  for (int i = 0; config.class_count > 0 && i < options.samples; ++i) {
    classes.push_back(i % config.class_count);
  }
  const prior::GeneratorOutput& out = generator.forward(z, classes);
  MeshArrays mesh = extract_mesh_arrays(template_mesh);
  const MeshMapDecoder decoder(template_mesh, config.mesh_resolution, config.mesh_resolution);
  render::RenderSettings settings;
  settings.width = settings.height = options.view_size;
  std::vector<Image> cells;
  for (int b = 0; b < options.samples; ++b) {
    PlanarMap texture(3, out.texture.h(), out.texture.w());
    texture.values =
        Eigen::Map<const Eigen::VectorXf>(out.texture.sample(b), texture.values.size());
    PlanarMap mesh_map(3, out.mesh_map.h(), out.mesh_map.w());
    mesh_map.values =
        Eigen::Map<const Eigen::VectorXf>(out.mesh_map.sample(b), mesh_map.values.size());
    mesh.vertices = decoder.vertices(mesh_map);
    cells.push_back(resized(image_from_texture(texture), options.view_size));
    for (Image& view : sample_views(mesh, texture, settings, options.views)) {
      cells.push_back(std::move(view));
    }
  }
  return contact_sheet(cells, options.views + 1);
}

Image sample_grid(TrainableGenerator& generator, const Mesh& template_mesh,
                  const SampleGridOptions& options) {
  generator.fold();
  return sample_grid(generator.generator(), template_mesh, options);
}

}  // namespace meshinv::train
