// Geometry hot paths of one inversion iteration, each against a baseline in the same run:
// - mesh map → vertices with the precomputed MeshMapDecoder vs rebuilding it per call (what a
//   per-call implementation that recomputes topology UVs, symmetry and frames pays);
// - the same for the adjoint;
// - projection and its backward pass on the deformed template.
// Run: build/bench/geometry_bench  (docs/performance.md has the figures)
#include <benchmark/benchmark.h>

#include <random>

#include "geometry/camera.h"
#include "geometry/mesh_map_decoder.h"
#include "geometry/template_sphere.h"

using namespace meshinv;

namespace {

PlanarMap random_mesh_map() {
  std::mt19937 rng(1);
  std::normal_distribution<float> normal(0.0f, 0.2f);
  PlanarMap map(3, 32, 32);
  for (Eigen::Index i = 0; i < map.values.size(); ++i) map.values[i] = normal(rng);
  return map;
}

void BM_DecodeMeshMap_Precomputed(benchmark::State& state) {
  const Mesh sphere = make_template_sphere(int(state.range(0)));
  const MeshMapDecoder decoder(sphere, 32, 32);
  const PlanarMap map = random_mesh_map();
  for (auto _ : state) benchmark::DoNotOptimize(decoder.vertices(map));
}
BENCHMARK(BM_DecodeMeshMap_Precomputed)->Arg(16)->Arg(31)->Unit(benchmark::kMicrosecond);

void BM_DecodeMeshMap_RebuiltPerCall(benchmark::State& state) {
  const Mesh sphere = make_template_sphere(int(state.range(0)));
  const PlanarMap map = random_mesh_map();
  for (auto _ : state) {
    const MeshMapDecoder decoder(sphere, 32, 32);
    benchmark::DoNotOptimize(decoder.vertices(map));
  }
}
BENCHMARK(BM_DecodeMeshMap_RebuiltPerCall)->Arg(16)->Arg(31)->Unit(benchmark::kMicrosecond);

void BM_DecodeMeshMapAdjoint_Precomputed(benchmark::State& state) {
  const Mesh sphere = make_template_sphere(int(state.range(0)));
  const MeshMapDecoder decoder(sphere, 32, 32);
  const MatrixX3fR upstream = MatrixX3fR::Random(Eigen::Index(sphere.n_vertices()), 3);
  for (auto _ : state) benchmark::DoNotOptimize(decoder.vertices_adjoint(upstream));
}
BENCHMARK(BM_DecodeMeshMapAdjoint_Precomputed)->Arg(16)->Arg(31)->Unit(benchmark::kMicrosecond);

void BM_ProjectForwardBackward(benchmark::State& state) {
  const Mesh sphere = make_template_sphere(int(state.range(0)));
  const MeshMapDecoder decoder(sphere, 32, 32);
  const MatrixX3fR vertices = decoder.vertices(random_mesh_map());
  WeakPerspectiveCamera<float> camera;
  camera.scale = 0.7f;
  camera.quaternion = Eigen::Vector4f(0.61f, 0.35f, -0.61f, 0.35f);
  const MatrixX3fR upstream = MatrixX3fR::Random(vertices.rows(), 3);
  for (auto _ : state) {
    benchmark::DoNotOptimize(project(camera, vertices));
    benchmark::DoNotOptimize(project_backward(camera, vertices, upstream));
  }
}
BENCHMARK(BM_ProjectForwardBackward)->Arg(16)->Arg(31)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
