// Post-processing of an inversion output: the facade with its defaults (weld + checks), the checks
// alone, and our wedge-UV Loop subdivision against OpenMesh's own LoopT (positions only) as the
// baseline, on the 16- and 31-ring templates.
#include <benchmark/benchmark.h>

#include <OpenMesh/Tools/Subdivider/Uniform/LoopT.hh>

#include "geometry/postprocess/postprocess.h"
#include "geometry/template_sphere.h"

using namespace meshinv;

namespace {

void BM_PostprocessDefaults(benchmark::State& state) {
  const Mesh sphere = make_template_sphere(int(state.range(0)));
  for (auto _ : state) {
    Mesh mesh = sphere;
    benchmark::DoNotOptimize(postprocess::postprocess(mesh, postprocess::PostprocessOptions()));
  }
}

void BM_CheckMesh(benchmark::State& state) {
  const Mesh sphere = make_template_sphere(int(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(postprocess::check_mesh(sphere));
}

void BM_LoopWithWedgeUvs(benchmark::State& state) {
  const Mesh sphere = make_template_sphere(int(state.range(0)));
  for (auto _ : state) {
    Mesh mesh = sphere;
    postprocess::subdivide(mesh, postprocess::SubdivisionScheme::loop, 1);
    benchmark::DoNotOptimize(mesh.n_faces());
  }
}

void BM_OpenMeshLoopBaseline(benchmark::State& state) {
  const Mesh sphere = make_template_sphere(int(state.range(0)));
  for (auto _ : state) {
    Mesh mesh = sphere;
    OpenMesh::Subdivider::Uniform::LoopT<Mesh> loop;
    loop(mesh, 1);
    benchmark::DoNotOptimize(mesh.n_faces());
  }
}

}  // namespace

BENCHMARK(BM_PostprocessDefaults)->Arg(16)->Arg(31)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CheckMesh)->Arg(16)->Arg(31)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoopWithWedgeUvs)->Arg(16)->Arg(31)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OpenMeshLoopBaseline)->Arg(16)->Arg(31)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
