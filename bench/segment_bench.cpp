// IS-Net segmentation (core/segment/isnet.h) on this machine's threads (OMP_NUM_THREADS, 2 for
// the figures): one 1024² forward of the real model (data/models/isnet.safetensors from
// scripts/fetch-segmenter.sh, or MESHINV_SEGMENTER), warm (buffers and Winograd kernels kept, as a
// batch runs) and cold (a freshly loaded network's first forward, as one `meshinv segment` runs),
// and the load itself. The ONNX Runtime peer runs the same file in the same session:
// bench/segment_speed.sh runs both (docs/performance.md has the figures).
// Run: OMP_NUM_THREADS=2 build/bench/segment_bench --benchmark_repetitions=3
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <memory>
#include <random>

#include "core/segment/default_segmenter.h"
#include "core/segment/isnet.h"
#include "geometry/error.h"

using namespace meshinv;

namespace {

// The model's path, or "" (and the benchmark skipped, saying why) when it has not been fetched.
std::string model_path(benchmark::State& state) {
  try {
    return segment::default_segmenter_path();
  } catch (const Error& e) {
    state.SkipWithError(e.what());
    return "";
  }
}

nn::Tensor photo_like_input(const nn::Shape& shape) {
  nn::Tensor x(shape);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> value(0.0f, 255.0f);
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = (value(rng) - 128.0f) / 256.0f;
  return x;
}

void report(benchmark::State& state, const segment::IsNet& net) {
  state.counters["GFLOP"] = net.forward_flops() / 1e9;
  state.counters["GFLOP/s"] = benchmark::Counter(net.forward_flops() * double(state.iterations()),
                                                 benchmark::Counter::kIsRate);
  state.counters["buffer_MiB"] = double(net.buffer_floats()) * 4 / (1 << 20);
}

void BM_IsNetForwardWarm(benchmark::State& state) {
  const std::string path = model_path(state);
  if (path.empty()) return;
  segment::IsNet net(path);
  const nn::Tensor x = photo_like_input(net.input_shape());
  net.forward(x);
  for (auto _ : state) benchmark::DoNotOptimize(net.forward(x).data());
  report(state, net);
}

void BM_IsNetForwardCold(benchmark::State& state) {
  const std::string path = model_path(state);
  if (path.empty()) return;
  std::unique_ptr<segment::IsNet> net;
  nn::Tensor x;
  for (auto _ : state) {
    state.PauseTiming();
    net = std::make_unique<segment::IsNet>(path);
    x = photo_like_input(net->input_shape());
    state.ResumeTiming();
    benchmark::DoNotOptimize(net->forward(x).data());
    state.PauseTiming();
    net.reset();
    state.ResumeTiming();
  }
}

void BM_IsNetLoad(benchmark::State& state) {
  const std::string path = model_path(state);
  if (path.empty()) return;
  for (auto _ : state) {
    segment::IsNet net(path);
    benchmark::DoNotOptimize(&net);
  }
}

}  // namespace

// Cold first and once: before it, no freed memory the allocator could hand back without new pages
// (it keeps what it is given back, see main).
BENCHMARK(BM_IsNetForwardCold)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1)
    ->Repetitions(1);
BENCHMARK(BM_IsNetForwardWarm)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_IsNetLoad)->Unit(benchmark::kMillisecond)->UseRealTime();

int main(int argc, char** argv) {
  // glibc returns large blocks to the system at free and maps them afresh (new pages, ~15 µs
  // each here) at the next allocation: keep them, as a long-running batch does.
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
