#include "core/train/batch_renderer.h"

#include "geometry/error.h"

namespace meshinv::train {
namespace {

render::RenderSettings training_render_settings(int image_size) {
  render::RenderSettings settings;
  settings.width = settings.height = image_size;
  settings.soft_silhouette = false;  // the PatchGAN reads the image only
  return settings;
}

PlanarMap sample_map(const nn::Tensor& maps, int b) {
  PlanarMap map(maps.c(), maps.h(), maps.w());
  map.values = Eigen::Map<const Eigen::VectorXf>(maps.sample(b), maps.sample_size());
  return map;
}

}  // namespace

BatchRenderer::BatchRenderer(const Mesh& template_mesh, int mesh_resolution, int image_size)
    : image_size_(image_size),
      mesh_(extract_mesh_arrays(template_mesh)),
      decoder_(template_mesh, mesh_resolution, mesh_resolution),
      smoothness_(template_mesh) {}

const nn::Tensor& BatchRenderer::render(const nn::Tensor& textures, const nn::Tensor& mesh_maps,
                                        const std::vector<WeakPerspectiveCamera<float>>& cameras) {
  const int n = textures.n();
  if (mesh_maps.n() != n || int(cameras.size()) != n) {
    throw Error("batch renderer: " + std::to_string(n) + " textures, " +
                std::to_string(mesh_maps.n()) + " mesh maps, " + std::to_string(cameras.size()) +
                " cameras");
  }
  while (int(renderers_.size()) < n) renderers_.emplace_back(training_render_settings(image_size_));
  textures_.resize(size_t(n));
  vertices_.resize(size_t(n));
  cameras_ = cameras;
  images_.resize(n, 3, image_size_, image_size_);
  const Eigen::Index pixels = Eigen::Index(image_size_) * image_size_;
  for (int b = 0; b < n; ++b) {
    textures_[size_t(b)] = sample_map(textures, b);
    vertices_[size_t(b)] = decoder_.vertices(sample_map(mesh_maps, b));
    const MatrixX3fR ndc = project(cameras[size_t(b)], vertices_[size_t(b)]);
    const render::RenderResult& r = renderers_[size_t(b)].render(ndc, mesh_, textures_[size_t(b)]);
    for (int c = 0; c < 3; ++c) {
      float* plane = images_.plane(b, c);
      for (Eigen::Index p = 0; p < pixels; ++p) plane[p] = r.image.pixels[size_t(p) * 3 + c];
    }
  }
  return images_;
}

void BatchRenderer::backward(const nn::Tensor& image_gradient, nn::Tensor& texture_gradient,
                             nn::Tensor& mesh_gradient) {
  nn::check_shape(image_gradient, images_.shape(), "batch renderer image gradient");
  const int n = images_.n();
  const PlanarMap& first = textures_.front();
  texture_gradient.resize(n, first.channels, first.height, first.width);
  const Eigen::Index pixels = Eigen::Index(image_size_) * image_size_;
  Image gradient(image_size_, image_size_, 3);
  for (int b = 0; b < n; ++b) {
    for (int c = 0; c < 3; ++c) {
      const float* plane = image_gradient.plane(b, c);
      for (Eigen::Index p = 0; p < pixels; ++p) gradient.pixels[size_t(p) * 3 + c] = plane[p];
    }
    const render::RenderGradient& g = renderers_[size_t(b)].backward(gradient, nullptr);
    std::copy(g.texture.values.data(), g.texture.values.data() + g.texture.values.size(),
              texture_gradient.sample(b));
    MatrixX3fR ndc_gradient = g.ndc;
    ndc_gradient.col(2).setZero();
    const ProjectionGradient<float> pg =
        project_backward(cameras_[size_t(b)], vertices_[size_t(b)], ndc_gradient);
    const PlanarMap map_gradient = decoder_.vertices_adjoint(pg.vertices);
    if (b == 0)
      mesh_gradient.resize(n, map_gradient.channels, map_gradient.height, map_gradient.width);
    std::copy(map_gradient.values.data(), map_gradient.values.data() + map_gradient.values.size(),
              mesh_gradient.sample(b));
  }
}

double BatchRenderer::flatness(const nn::Tensor& mesh_maps, float weight, int batch_samples,
                               nn::Tensor* mesh_gradient) const {
  const int n = batch_samples;
  double total = 0.0;
  for (int b = 0; b < mesh_maps.n(); ++b) {
    const loss::SmoothnessValue flat =
        smoothness_.evaluate(decoder_.vertices(sample_map(mesh_maps, b)));
    total += flat.value / n;
    if (mesh_gradient) {
      nn::check_shape(*mesh_gradient, mesh_maps.shape(), "flatness mesh-map gradient");
      const PlanarMap g =
          decoder_.vertices_adjoint(MatrixX3fR(flat.gradient * (weight / float(n))));
      Eigen::Map<Eigen::VectorXf>(mesh_gradient->sample(b), mesh_gradient->sample_size()) +=
          g.values;
    }
  }
  return total;
}

}  // namespace meshinv::train
