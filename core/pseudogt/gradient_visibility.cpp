#include "core/pseudogt/gradient_visibility.h"

#include <algorithm>
#include <string>

#include "core/render/renderer.h"
#include "geometry/error.h"

namespace meshinv::pseudogt {

std::vector<float> resize_bilinear(const std::vector<float>& map, int width, int height,
                                   int out_width, int out_height) {
  std::vector<float> out(size_t(out_width) * out_height);
  // Source coordinate of an output pixel centre: (i + 0.5)·scale − 0.5, clamped at 0 (PyTorch's
  // area_pixel_compute_source_index for align_corners=False).
  auto source = [](int i, int in, int out_size, int& i0, int& i1, float& w) {
    const float scale = float(in) / float(out_size);
    const float s = std::max(0.0f, (float(i) + 0.5f) * scale - 0.5f);
    i0 = std::min(int(s), in - 1);
    i1 = std::min(i0 + 1, in - 1);
    w = s - float(i0);
  };
  for (int y = 0; y < out_height; ++y) {
    int y0, y1;
    float wy;
    source(y, height, out_height, y0, y1, wy);
    for (int x = 0; x < out_width; ++x) {
      int x0, x1;
      float wx;
      source(x, width, out_width, x0, x1, wx);
      const auto at = [&](int xx, int yy) { return map[size_t(yy) * width + xx]; };
      out[size_t(y) * out_width + x] = (1 - wy) * ((1 - wx) * at(x0, y0) + wx * at(x1, y0)) +
                                       wy * ((1 - wx) * at(x0, y1) + wx * at(x1, y1));
    }
  }
  return out;
}

std::vector<unsigned char> gradient_visibility(const MatrixX3fR& ndc, const MeshArrays& mesh,
                                               int width, int height,
                                               const GradientVisibilityOptions& options) {
  const int size = options.gradient_texture_size > 0 ? options.gradient_texture_size : 0;
  const int tex_w = size ? size : width, tex_h = size ? size : height;
  if (width < 2 || height < 2 || tex_w < 2 || tex_h < 2 || options.render_size < 2) {
    throw Error("gradient visibility: texture and render sizes must be at least 2");
  }
  render::RenderSettings settings;
  settings.width = settings.height = options.render_size;
  settings.soft_silhouette = false;
  settings.threads = options.threads;
  render::Renderer renderer(settings);
  const PlanarMap texture(3, tex_h, tex_w);
  const render::RenderResult& r = renderer.render(ndc, mesh, texture);
  Image ones(r.image.width, r.image.height, 3);
  std::fill(ones.pixels.begin(), ones.pixels.end(), 1.0f);
  const render::RenderGradient& g = renderer.backward(ones, nullptr);
  // Every entry is a sum of non-negative bilinear weights: "> 0 in any channel" is "sum > 0".
  std::vector<float> touched(size_t(tex_w) * tex_h, 0.0f);
  for (int c = 0; c < 3; ++c) {
    for (Eigen::Index i = 0; i < g.texture.plane_size(); ++i) {
      touched[size_t(i)] += g.texture.values[c * g.texture.plane_size() + i];
    }
  }
  const std::vector<float> resized = (tex_w == width && tex_h == height)
                                         ? touched
                                         : resize_bilinear(touched, tex_w, tex_h, width, height);
  std::vector<unsigned char> visible(resized.size());
  for (size_t i = 0; i < resized.size(); ++i) visible[i] = resized[i] > 0.0f ? 1 : 0;
  return visible;
}

}  // namespace meshinv::pseudogt
