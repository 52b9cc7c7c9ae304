#include "core/dataset/dataset_view.h"

#include <algorithm>

#include "geometry/error.h"

namespace meshinv::dataset {

MeshArrays two_sided(const MeshArrays& mesh) {
  MeshArrays both = mesh;
  const Eigen::Index n = mesh.faces.rows();
  both.faces.resize(2 * n, 3);
  both.face_uvs.resize(2 * n, 3);
  both.faces.topRows(n) = mesh.faces;
  both.face_uvs.topRows(n) = mesh.face_uvs;
  for (Eigen::Index f = 0; f < n; ++f) {
    both.faces.row(n + f) << mesh.faces(f, 0), mesh.faces(f, 2), mesh.faces(f, 1);
    both.face_uvs.row(n + f) << mesh.face_uvs(f, 0), mesh.face_uvs(f, 2), mesh.face_uvs(f, 1);
  }
  return both;
}

render::RenderSettings dataset_render_settings(int size) {
  render::RenderSettings settings;
  settings.width = settings.height = size;
  settings.shading = true;
  settings.lambert.black = 0.0f;
  settings.soft_silhouette = false;
  settings.threads = 1;
  return settings;
}

ViewImages render_dataset_view(render::Renderer& renderer, const MeshArrays& mesh,
                               const PlanarMap& texture, const WeakPerspectiveCamera<float>& camera,
                               const Image& background) {
  const render::RenderSettings& s = renderer.settings();
  if (background.width != s.width || background.height != s.height || background.channels != 3) {
    throw Error("dataset view: the background must be RGB of the render size");
  }
  const render::RenderResult& r = renderer.render(project(camera, mesh.vertices), mesh, texture);
  ViewImages out;
  out.photo = background;
  out.mask = r.hard_mask;
  for (size_t p = 0; p < r.hard_mask.pixels.size(); ++p) {
    if (r.hard_mask.pixels[p] <= 0.5f) continue;
    ++out.covered_pixels;
    for (size_t c = 0; c < 3; ++c) {
      out.photo.pixels[3 * p + c] = std::clamp(r.image.pixels[3 * p + c], 0.0f, 1.0f);
    }
  }
  return out;
}

PlanarMap unit_texture(const Image& image) {
  PlanarMap map(3, image.height, image.width);
  for (int c = 0; c < 3; ++c) {
    const int ch = std::min(c, image.channels - 1);
    for (int y = 0; y < image.height; ++y) {
      for (int x = 0; x < image.width; ++x) map.at(c, y, x) = image.at(x, y, ch);
    }
  }
  return map;
}

}  // namespace meshinv::dataset
