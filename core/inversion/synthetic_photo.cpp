#include "core/inversion/synthetic_photo.h"

#include "core/render/renderer.h"
#include "geometry/error.h"
#include "geometry/mesh_map_decoder.h"
#include "geometry/template_sphere.h"
#include "geometry/texture_image.h"

namespace meshinv::inversion {

SyntheticPhoto render_generator_sample(prior::Generator& generator, const nn::Tensor& z,
                                       const std::vector<std::int64_t>& classes,
                                       const WeakPerspectiveCamera<float>& camera, int size) {
  const prior::GeneratorOutput& out = generator.forward(z, classes);
  SyntheticPhoto sample;
  sample.texture = PlanarMap(out.texture.c(), out.texture.h(), out.texture.w());
  sample.texture.values = out.texture.flat();
  PlanarMap mesh_map(out.mesh_map.c(), out.mesh_map.h(), out.mesh_map.w());
  mesh_map.values = out.mesh_map.flat();
  const Mesh sphere = make_template_sphere(generator.config().template_rings);
  sample.vertices = MeshMapDecoder(sphere, mesh_map.width, mesh_map.height).vertices(mesh_map);
  render::RenderSettings settings;
  settings.width = settings.height = size;
  settings.soft_silhouette = false;
  render::Renderer renderer(settings);
  const MeshArrays mesh = extract_mesh_arrays(sphere);
  const render::RenderResult& r =
      renderer.render(project(camera, sample.vertices), mesh, sample.texture);
  sample.photo = Image(size, size, 3);
  bool any = false;
  for (size_t p = 0; p < r.hard_mask.pixels.size(); ++p) {
    const bool covered = r.hard_mask.pixels[p] > 0;
    any = any || covered;
    for (size_t c = 0; c < 3; ++c) {
      sample.photo.pixels[p * 3 + c] = covered ? image_value(r.image.pixels[p * 3 + c]) : 1.0f;
    }
  }
  if (!any) throw Error("synthetic photo: the camera shows nothing of the sample");
  sample.mask = r.hard_mask;
  return sample;
}

}  // namespace meshinv::inversion
