// The renderer at the inversion size (256²), each figure against a baseline in the same run:
// - binned Renderer vs the per-pixel loop over all faces (DIB-R's CUDA kernel, run on a CPU;
//   tests/support/naive_rasterizer) for the 16-ring template (960 faces) and a 19,800-face sphere;
// - the full forward (hard + soft) vs the hard pass alone (soft-pass cost);
// - forward + backward;
// - the first call of a new Renderer (fresh buffers: page faults) vs the calls after it.
// Every steady-state benchmark makes one untimed call first: Google Benchmark runs the function
// once per repetition and per iteration-count trial, and a renderer's first call (about 2,300 new
// pages, ~30 ms on this VM) spread over a run's ~100 iterations added ~0.3 ms to each, while the
// inversion makes it once per 700 calls. "page_faults" counts the faults per timed iteration.
// - the alternative primary-hit strategy: Embree (refit + coherent rtcIntersect16) for the
//   visible face of every pixel, vs our binned hard pass.
// Run: build/bench/render_bench  (docs/performance.md has the figures)
#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>
#include <sys/resource.h>

#include <random>

#include "core/render/renderer.h"
#include "geometry/camera.h"
#include "geometry/template_sphere.h"
#include "tests/support/naive_rasterizer.h"

using namespace meshinv;
using namespace meshinv::render;

namespace {

struct Scene {
  MeshArrays mesh;
  MatrixX3fR ndc;
  PlanarMap texture;
  Image image_gradient, soft_gradient;
};

// 16-ring template (960 faces) or a 100 × 100 sphere (19,800 faces), posed as in inversion.
const Scene& scene(int faces) {
  static Scene small, large;
  Scene& s = faces < 5000 ? small : large;
  if (s.mesh.faces.rows() == 0) {
    s.mesh = extract_mesh_arrays(faces < 5000 ? make_template_sphere(16)
                                              : make_template_sphere(100, 100));
    WeakPerspectiveCamera<float> camera;
    camera.scale = 0.7f;
    camera.quaternion = Eigen::Vector4f(0.6124f, 0.3536f, -0.6124f, 0.3536f);
    s.ndc = project(camera, s.mesh.vertices);
    std::mt19937 rng(3);
    std::normal_distribution<float> normal;
    s.texture = PlanarMap(3, 512, 512);
    for (Eigen::Index i = 0; i < s.texture.values.size(); ++i) s.texture.values[i] = normal(rng);
    s.image_gradient = Image(256, 256, 3);
    s.soft_gradient = Image(256, 256, 1);
    for (float& x : s.image_gradient.pixels) x = normal(rng);
    for (float& x : s.soft_gradient.pixels) x = normal(rng);
  }
  return s;
}

long page_faults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt + usage.ru_majflt;
}

// Faults per iteration of the timed loop, from the fault count when it started.
void report_page_faults(benchmark::State& state, long faults_before) {
  state.counters["page_faults"] =
      benchmark::Counter(double(page_faults() - faults_before), benchmark::Counter::kAvgIterations);
}

RenderSettings settings_for(bool soft, int threads) {
  RenderSettings settings;
  settings.threads = threads;
  settings.soft_silhouette = soft;
  return settings;
}

// Forward only: the hard pass alone, or with the soft silhouette (the inversion forward).
void BM_Render_Forward(benchmark::State& state, bool soft) {
  const Scene& s = scene(int(state.range(0)));
  Renderer renderer(settings_for(soft, 1));
  renderer.render(s.ndc, s.mesh, s.texture);  // untimed: the first call's fresh pages
  const long faults = page_faults();
  for (auto _ : state) {
    benchmark::DoNotOptimize(renderer.render(s.ndc, s.mesh, s.texture).image.pixels.data());
  }
  report_page_faults(state, faults);
}
BENCHMARK_CAPTURE(BM_Render_Forward, Hard, false)
    ->Arg(960)
    ->Arg(19800)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Render_Forward, HardAndSoft, true)
    ->Arg(960)
    ->Arg(19800)
    ->Unit(benchmark::kMillisecond);

void BM_Render_ForwardBackward(benchmark::State& state, int threads) {
  const Scene& s = scene(int(state.range(0)));
  Renderer renderer(settings_for(true, threads));
  renderer.render(s.ndc, s.mesh, s.texture);  // untimed: the first call's fresh pages
  renderer.backward(s.image_gradient, &s.soft_gradient);
  const long faults = page_faults();
  for (auto _ : state) {
    renderer.render(s.ndc, s.mesh, s.texture);
    benchmark::DoNotOptimize(renderer.backward(s.image_gradient, &s.soft_gradient).ndc.data());
  }
  report_page_faults(state, faults);
}
BENCHMARK_CAPTURE(BM_Render_ForwardBackward, OneThread, 1)
    ->Arg(960)
    ->Arg(19800)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Render_ForwardBackward, TwoThreads, 2)
    ->Arg(960)
    ->Arg(19800)
    ->Unit(benchmark::kMillisecond);

// A new Renderer's first forward + backward (what each benchmark run paid once before the
// untimed first call above): its buffers' pages are touched for the first time.
void BM_Render_FirstCall(benchmark::State& state) {
  const Scene& s = scene(int(state.range(0)));
  const long faults = page_faults();
  for (auto _ : state) {
    Renderer renderer(settings_for(true, 1));
    renderer.render(s.ndc, s.mesh, s.texture);
    benchmark::DoNotOptimize(renderer.backward(s.image_gradient, &s.soft_gradient).ndc.data());
  }
  report_page_faults(state, faults);
}
BENCHMARK(BM_Render_FirstCall)->Arg(960)->Unit(benchmark::kMillisecond);

void BM_NaivePerPixelLoop_Forward(benchmark::State& state) {
  const Scene& s = scene(int(state.range(0)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        test::naive_render(s.ndc, s.mesh, s.texture, 256, 256).image.pixels.data());
  }
}
BENCHMARK(BM_NaivePerPixelLoop_Forward)
    ->Arg(960)
    ->Arg(19800)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

// Embree alternative for the primary hit only: refit the deformed mesh, then one coherent
// orthographic ray per pixel centre (weak perspective), the nearest (largest z) hit per pixel.
void BM_EmbreePrimaryHit(benchmark::State& state) {
  const Scene& s = scene(int(state.range(0)));
  RTCDevice device = rtcNewDevice("threads=1");
  RTCScene rtc_scene = rtcNewScene(device);
  rtcSetSceneBuildQuality(rtc_scene, RTC_BUILD_QUALITY_LOW);
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  rtcSetGeometryBuildQuality(geometry, RTC_BUILD_QUALITY_REFIT);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0,
                                                               RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                               size_t(s.ndc.rows())));
  auto* indices = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                              3 * sizeof(unsigned), size_t(s.mesh.faces.rows())));
  for (Eigen::Index i = 0; i < s.mesh.faces.size(); ++i)
    indices[i] = unsigned(s.mesh.faces.data()[i]);
  std::copy_n(s.ndc.data(), s.ndc.size(), vertices);
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(rtc_scene, geometry);
  rtcCommitScene(rtc_scene);
  std::vector<int> face(256 * 256);
  for (auto _ : state) {
    std::copy_n(s.ndc.data(), s.ndc.size(), vertices);
    rtcUpdateGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0);
    rtcCommitGeometry(geometry);
    rtcCommitScene(rtc_scene);
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    for (int row = 0; row < 256; ++row) {
      for (int col0 = 0; col0 < 256; col0 += 16) {
        alignas(64) RTCRayHit16 rays;
        alignas(64) int valid[16];
        for (int k = 0; k < 16; ++k) {
          const Eigen::Vector2f p = pixel_center_ndc(col0 + k, row, 256, 256);
          valid[k] = -1;
          rays.ray.org_x[k] = p.x();
          rays.ray.org_y[k] = p.y();
          rays.ray.org_z[k] = 10.0f;
          rays.ray.dir_x[k] = rays.ray.dir_y[k] = 0.0f;
          rays.ray.dir_z[k] = -1.0f;
          rays.ray.tnear[k] = 0.0f;
          rays.ray.tfar[k] = 1e30f;
          rays.ray.mask[k] = ~0u;
          rays.ray.flags[k] = 0;
          rays.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
        }
        rtcIntersect16(valid, rtc_scene, &context, &rays);
        for (int k = 0; k < 16; ++k) {
          face[size_t(row * 256 + col0 + k)] =
              rays.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID ? -1 : int(rays.hit.primID[k]);
        }
      }
    }
    benchmark::DoNotOptimize(face.data());
  }
  rtcReleaseScene(rtc_scene);
  rtcReleaseGeometry(geometry);
  rtcReleaseDevice(device);
}
BENCHMARK(BM_EmbreePrimaryHit)->Arg(960)->Arg(19800)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
