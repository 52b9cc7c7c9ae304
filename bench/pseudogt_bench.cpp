// The pseudo-GT tool's visibility and projection, each against a baseline in the same run:
// - Embree scene update after a deformation: refit (what EmbreeScene::set_vertices does) vs a
//   full rebuild;
// - first-hit visibility of the 512² atlas samples: 16-ray packets (rtcOccluded16, what
//   unoccluded_in_ndc does) vs one rtcOccluded1 per sample;
// - texel visibility of the whole texture: the Embree projection (TextureProjector::project,
//   512²) vs the reference's gradient visibility (render at 1024², backward, resize).
// Run: build/bench/pseudogt_bench  (docs/performance.md has the figures)
#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>

#include <Eigen/Geometry>

#include "core/pseudogt/gradient_visibility.h"
#include "geometry/embree_scene.h"
#include "geometry/surface_visibility.h"
#include "geometry/template_sphere.h"
#include "geometry/texture_projection.h"

using namespace meshinv;

namespace {

constexpr int kTexture = 512;

WeakPerspectiveCamera<float> camera() {
  WeakPerspectiveCamera<float> c;
  c.scale = 0.7f;
  const Eigen::Quaternionf q = Eigen::AngleAxisf(0.3f, Eigen::Vector3f::UnitX()) *
                               Eigen::AngleAxisf(0.8f, Eigen::Vector3f::UnitY());
  c.quaternion = Eigen::Vector4f(q.w(), q.x(), q.y(), q.z());
  return c;
}

// The 31-ring template (1920 faces), wobbled so that it self-occludes a little.
MatrixX3fR wobbled(const MeshArrays& mesh, float phase) {
  MatrixX3fR v = mesh.vertices;
  for (Eigen::Index i = 0; i < v.rows(); ++i) {
    v.row(i) *= 1.0f + 0.15f * std::sin(5.0f * v(i, 0) + 3.0f * v(i, 1) + phase);
  }
  return v;
}

struct Fixture {
  Mesh sphere = make_template_sphere(31);
  MeshArrays mesh = extract_mesh_arrays(sphere);
  MatrixX3fR ndc = project(camera(), wobbled(mesh, 0.0f));
  UvAtlasSamples atlas = rasterize_uv_atlas(mesh, kTexture, kTexture, TexelRows::corner_aligned);
  MatrixX3fR points = sample_points(atlas, mesh.faces, ndc);
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void BM_EmbreeScene_Refit(benchmark::State& state) {
  const Fixture& f = fixture();
  EmbreeScene scene(f.ndc, f.mesh.faces);
  const MatrixX3fR other = project(camera(), wobbled(f.mesh, 1.0f));
  bool flip = false;
  for (auto _ : state) {
    scene.set_vertices((flip = !flip) ? other : f.ndc);
    benchmark::DoNotOptimize(scene.handle());
  }
}
BENCHMARK(BM_EmbreeScene_Refit)->Unit(benchmark::kMicrosecond);

void BM_EmbreeScene_Rebuild(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state) {
    EmbreeScene scene(f.ndc, f.mesh.faces);
    benchmark::DoNotOptimize(scene.handle());
  }
}
BENCHMARK(BM_EmbreeScene_Rebuild)->Unit(benchmark::kMicrosecond);

void BM_Visibility_Packets16(benchmark::State& state) {
  const Fixture& f = fixture();
  const EmbreeScene scene(f.ndc, f.mesh.faces);
  const float tolerance = visibility_tolerance(scene);
  for (auto _ : state) benchmark::DoNotOptimize(unoccluded_in_ndc(scene, f.points, tolerance));
  state.counters["rays/s"] = benchmark::Counter(double(f.points.rows()) * state.iterations(),
                                                benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Visibility_Packets16)->Unit(benchmark::kMillisecond);

void BM_Visibility_SingleRays(benchmark::State& state) {
  const Fixture& f = fixture();
  const EmbreeScene scene(f.ndc, f.mesh.faces);
  const float tolerance = visibility_tolerance(scene);
  const float origin_z = scene.upper().z() + 1.0f;
  std::vector<unsigned char> visible(size_t(f.points.rows()));
  for (auto _ : state) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    for (Eigen::Index i = 0; i < f.points.rows(); ++i) {
      RTCRay ray;
      ray.org_x = f.points(i, 0);
      ray.org_y = f.points(i, 1);
      ray.org_z = origin_z;
      ray.dir_x = ray.dir_y = 0.0f;
      ray.dir_z = -1.0f;
      ray.tnear = 0.0f;
      ray.tfar = std::max(0.0f, origin_z - f.points(i, 2) - tolerance);
      ray.mask = ~0u;
      ray.flags = 0;
      ray.time = 0.0f;
      ray.id = 0;
      rtcOccluded1(scene.handle(), &context, &ray);
      visible[size_t(i)] = ray.tfar >= 0.0f;
    }
    benchmark::DoNotOptimize(visible.data());
  }
  state.counters["rays/s"] = benchmark::Counter(double(f.points.rows()) * state.iterations(),
                                                benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Visibility_SingleRays)->Unit(benchmark::kMillisecond);

void BM_TexelVisibility_EmbreeProjection(benchmark::State& state) {
  const Fixture& f = fixture();
  TextureProjectionOptions options;
  options.width = options.height = kTexture;
  options.rows = TexelRows::corner_aligned;
  TextureProjector projector(f.sphere, options);
  Image photo(256, 256, 3), mask(256, 256, 1);
  std::fill(mask.pixels.begin(), mask.pixels.end(), 1.0f);
  const MatrixX3fR vertices = wobbled(f.mesh, 0.0f);
  for (auto _ : state) {
    benchmark::DoNotOptimize(projector.project(vertices, camera(), photo, mask).filled_texels);
  }
}
BENCHMARK(BM_TexelVisibility_EmbreeProjection)->Unit(benchmark::kMillisecond);

void BM_TexelVisibility_ReferenceGradient(benchmark::State& state) {
  const Fixture& f = fixture();
  pseudogt::GradientVisibilityOptions options;  // 1024² render, one thread
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        pseudogt::gradient_visibility(f.ndc, f.mesh, kTexture, kTexture, options));
  }
}
BENCHMARK(BM_TexelVisibility_ReferenceGradient)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
