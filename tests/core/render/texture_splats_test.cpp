#include "core/render/texture_splats.h"

#include <doctest/doctest.h>

#include <random>

#include "core/render/renderer.h"
#include "geometry/camera.h"
#include "geometry/template_sphere.h"

using namespace meshinv;
using namespace meshinv::render;

namespace {

// The phases in the order an OpenMP region runs them; each "thread" owns a contiguous share of
// the pixels, as the renderer's static schedule gives it.
void splat_all(TextureSplats& splats, PlanarMap& gradient, const std::vector<BilinearTap>& taps,
               const std::vector<float>& g, int channels, int height, int width, int threads) {
  splats.start(height, threads);
  const auto owner = [&](size_t i) { return int(i * size_t(threads) / taps.size()); };
  for (size_t i = 0; i < taps.size(); ++i) splats.count(owner(i), taps[i].y0);
  splats.place();
  for (size_t i = 0; i < taps.size(); ++i) splats.record(owner(i), taps[i].y0, int(i));
  std::vector<CompactTap> compact(taps.size());
  for (size_t i = 0; i < taps.size(); ++i) compact[i] = compact_tap(taps[i]);
  splats.prepare_gradient(gradient, channels, width);
  std::vector<int> pixels(taps.size());
  for (size_t i = 0; i < taps.size(); ++i) pixels[i] = int(taps.size() - 1 - i);  // not the slot
  std::vector<float> g_by_pixel(g.size());
  for (size_t i = 0; i < taps.size(); ++i) {
    std::copy_n(&g[i * size_t(channels)], channels,
                &g_by_pixel[size_t(pixels[i]) * size_t(channels)]);
  }
  for (int t = 0; t < threads; ++t) {
    splats.accumulate(t, compact.data(), pixels.data(), g_by_pixel.data(), gradient);
  }
  splats.add_borders(gradient);
}

PlanarMap plain_adjoint(const std::vector<BilinearTap>& taps, const std::vector<float>& g,
                        int channels, int height, int width) {
  PlanarMap reference(channels, height, width);
  for (size_t i = 0; i < taps.size(); ++i) {
    sample_bilinear_adjoint(reference, taps[i], &g[i * size_t(channels)]);
  }
  return reference;
}

float max_difference(const PlanarMap& a, const PlanarMap& b) {
  return (a.values - b.values).cwiseAbs().maxCoeff();
}

}  // namespace

TEST_CASE("texture splats equal the plain bilinear adjoint, for any thread count, when reused") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> uniform(-0.2f, 1.2f);  // u wraps, v clamps
  std::normal_distribution<float> normal;
  struct Shape {
    int channels, height, width;
  };
  for (const Shape shape : {Shape{3, 64, 64}, Shape{3, 1, 16}, Shape{1, 16, 1}, Shape{5, 33, 17}}) {
    TextureSplats splats;
    PlanarMap gradient;
    for (int round = 0; round < 3; ++round) {  // reuse: last round's texels must be cleared
      std::vector<BilinearTap> taps;
      std::vector<float> g;
      const int count = round == 1 ? 40 : 700;  // the small round leaves most texels untouched
      for (int i = 0; i < count; ++i) {
        taps.push_back(bilinear_tap(uniform(rng), uniform(rng), shape.width, shape.height));
        for (int c = 0; c < shape.channels; ++c) g.push_back(normal(rng));
      }
      const PlanarMap reference = plain_adjoint(taps, g, shape.channels, shape.height, shape.width);
      for (const int threads : {1, 2, 3}) {
        splat_all(splats, gradient, taps, g, shape.channels, shape.height, shape.width, threads);
        CHECK(max_difference(gradient, reference) <= 1e-5f);
      }
    }
  }
}

TEST_CASE("renderer texture gradient equals the plain adjoint per pixel on the 19,800-face mesh") {
  // The renderer's other tests cover the template, the deformed template and the chicken; this
  // one the large mesh at the generator's 512² texture size (1 MB channel planes).
  const MeshArrays mesh = extract_mesh_arrays(make_template_sphere(100, 100));
  REQUIRE(mesh.faces.rows() == 19800);
  WeakPerspectiveCamera<float> camera;
  camera.scale = 0.7f;
  camera.quaternion = Eigen::Vector4f(0.6124f, 0.3536f, -0.6124f, 0.3536f);
  const MatrixX3fR ndc = project(camera, mesh.vertices);
  std::mt19937 rng(5);
  std::normal_distribution<float> normal;
  PlanarMap texture(3, 512, 512);
  for (Eigen::Index i = 0; i < texture.values.size(); ++i) texture.values[i] = normal(rng);
  Image g(256, 256, 3);
  for (float& x : g.pixels) x = normal(rng);
  for (const int threads : {1, 2}) {
    RenderSettings settings;
    settings.threads = threads;
    settings.soft_silhouette = false;
    Renderer renderer(settings);
    const RenderResult& r = renderer.render(ndc, mesh, texture);
    PlanarMap reference(3, 512, 512);
    int covered = 0;
    for (int row = 0; row < 256; ++row) {
      for (int col = 0; col < 256; ++col) {
        const int f = r.face[size_t(row) * 256 + size_t(col)];
        if (f < 0) continue;
        ++covered;
        const Eigen::Vector3f w = renderer.barycentrics(col, row);
        const auto corner = [&](int k) -> Eigen::Vector2f {
          return mesh.uvs.row(mesh.face_uvs(f, k)).transpose();
        };
        const Eigen::Vector2f uv = w[0] * corner(0) + w[1] * corner(1) + w[2] * corner(2);
        sample_bilinear_adjoint(reference, bilinear_tap(uv.x(), uv.y(), 512, 512),
                                &g.pixels[(size_t(row) * 256 + size_t(col)) * 3]);
      }
    }
    CHECK(covered > 20000);
    const RenderGradient& gradient = renderer.backward(g, nullptr);
    // uv rounds differently here and in the hard pass (FMA contraction): at 512 texels one float
    // ulp of u moves a tap weight by ~3e-5.
    CHECK(max_difference(gradient.texture, reference) <=
          1e-4f * reference.values.cwiseAbs().maxCoeff());
  }
}
