// The official-size ConvMesh generator (13.06 M parameters, 512² texture) on this machine's
// threads (OMP_NUM_THREADS, 2 for the figures): forward and forward + VJP to z (the inversion's
// step) at batch 1 and 8, plus single convolutions of the two kinds the network has: 3×3 with
// many channels (most of the work) and the 5×5, 3-channel texture head at 512 × 256. The PyTorch
// CPU peer runs the same architecture in the same session: bench/generator_torch_peer.py (its
// `conv` mode: the single convolutions and their input gradients).
// Run: OMP_NUM_THREADS=2 build/bench/generator_bench  (docs/performance.md has the figures)
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <cstdint>
#include <random>
#include <vector>

#include "bench/generator_inputs.h"
#include "core/nn/precision.h"
#include "core/prior/generator.h"

using namespace meshinv;
using bench::classes;
using bench::random_tensor;

namespace {

prior::Generator& official_generator() {
  static prior::Generator generator = [] {
    prior::Generator g{prior::GeneratorConfig()};
    g.initialize_weights(1);
    std::mt19937 rng(2);
    std::normal_distribution<float> normal(0.0f, 0.01f);
    for (const nn::StateEntry& e : g.state()) {
      if (e.name.rfind("conv_mesh", 0) == 0) {
        for (Eigen::Index i = 0; i < e.tensor->size(); ++i) e.tensor->data()[i] = normal(rng);
      }
    }
    return g;
  }();
  return generator;
}

// The benchmark's precision argument: 0 fp32, 1 bf16 (skipped where the CPU has no bf16).
bool set_precision(benchmark::State& state, int argument, nn::Precision& precision) {
  precision = state.range(argument) ? nn::Precision::bf16 : nn::Precision::fp32;
  if (precision == nn::Precision::bf16 && !nn::bf16_products_available()) {
    state.SkipWithError("no AVX512_BF16 on this CPU");
    return false;
  }
  state.SetLabel(nn::precision_name(precision));
  return true;
}

void report(benchmark::State& state, double flops) {
  state.counters["GFLOP/s"] =
      benchmark::Counter(flops * double(state.iterations()) * 1e-9, benchmark::Counter::kIsRate);
}

void BM_GeneratorForward(benchmark::State& state) {
  const int batch = int(state.range(0));
  prior::Generator& g = official_generator();
  nn::Precision precision;
  if (!set_precision(state, 1, precision)) return;
  g.set_precision(precision);
  const nn::Tensor z = random_tensor({batch, 64, 1, 1}, 3);
  g.forward(z, classes(batch));  // buffers
  for (auto _ : state) benchmark::DoNotOptimize(g.forward(z, classes(batch)).texture.data());
  report(state, g.forward_flops_per_sample() * batch);
}

void BM_GeneratorForwardVjp(benchmark::State& state) {
  const int batch = int(state.range(0));
  prior::Generator& g = official_generator();
  nn::Precision precision;
  if (!set_precision(state, 1, precision)) return;
  g.set_precision(precision);
  const nn::Tensor z = random_tensor({batch, 64, 1, 1}, 4);
  const prior::GeneratorOutput& out = g.forward(z, classes(batch));
  const nn::Tensor texture_gradient = random_tensor(out.texture.shape(), 5);
  const nn::Tensor mesh_gradient = random_tensor(out.mesh_map.shape(), 6);
  nn::Tensor z_gradient;
  g.backward(texture_gradient, mesh_gradient, &z_gradient, false);
  for (auto _ : state) {
    g.forward(z, classes(batch));
    g.backward(texture_gradient, mesh_gradient, &z_gradient, false);
    benchmark::DoNotOptimize(z_gradient.data());
  }
  // The input-gradient convolutions cost what the forward ones do.
  report(state, 2.0 * g.forward_flops_per_sample() * batch);
}

// One convolution: args = in, out, kernel, height, width, batch, precision.
void BM_Conv(benchmark::State& state) {
  const int in = int(state.range(0)), out = int(state.range(1)), k = int(state.range(2));
  nn::Conv2dOptions options;
  options.kernel_h = options.kernel_w = k;
  options.pad_h = options.pad_w = k / 2;
  options.mode_w = nn::PaddingMode::replicate;
  options.bias = false;
  nn::Conv2d conv("conv", in, out, options);
  nn::Precision precision;
  if (!set_precision(state, 6, precision)) return;
  conv.set_precision(precision);
  conv.weight.value = random_tensor(conv.weight.value.shape(), 7);
  const nn::Tensor x =
      random_tensor({int(state.range(5)), in, int(state.range(3)), int(state.range(4))}, 8);
  nn::Tensor y;
  conv.forward(x, y);
  for (auto _ : state) {
    conv.forward(x, y);
    benchmark::DoNotOptimize(y.data());
  }
  report(state, conv.forward_flops(x.shape()));
}

// The input gradient of the same convolutions (the VJP's other half), same args.
void BM_ConvInputGradient(benchmark::State& state) {
  const int in = int(state.range(0)), out = int(state.range(1)), k = int(state.range(2));
  nn::Conv2dOptions options;
  options.kernel_h = options.kernel_w = k;
  options.pad_h = options.pad_w = k / 2;
  options.mode_w = nn::PaddingMode::replicate;
  options.bias = false;
  nn::Conv2d conv("conv", in, out, options);
  nn::Precision precision;
  if (!set_precision(state, 6, precision)) return;
  conv.set_precision(precision);
  conv.weight.value = random_tensor(conv.weight.value.shape(), 7);
  const nn::Tensor x =
      random_tensor({int(state.range(5)), in, int(state.range(3)), int(state.range(4))}, 8);
  nn::Tensor y, dx;
  conv.forward(x, y);
  const nn::Tensor dy = random_tensor(y.shape(), 9);
  conv.backward(dy, &dx, false);
  for (auto _ : state) {
    conv.backward(dy, &dx, false);
    benchmark::DoNotOptimize(dx.data());
  }
  report(state, conv.forward_flops(x.shape()));
}

// The layers both convolution benchmarks time (in, out, kernel, height, width, batch), each in
// fp32 and bf16.
void generator_layers(benchmark::internal::Benchmark* b) {
  for (const std::vector<int64_t>& layer : std::vector<std::vector<int64_t>>{
           {128, 128, 3, 256, 128, 1},  // blk5 convs
           {256, 256, 3, 64, 32, 1},    // blk3b
           {128, 64, 3, 512, 256, 1},   // blk6 conv1
           {64, 3, 5, 512, 256, 1}}) {  // conv_final: small-channel, high-resolution
    for (const int64_t precision : {0, 1}) {
      std::vector<int64_t> args = layer;
      args.push_back(precision);
      b->Args(args);
    }
  }
}

}  // namespace

BENCHMARK(BM_GeneratorForward)
    ->ArgsProduct({{1, 8}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2)
    ->UseRealTime();
BENCHMARK(BM_GeneratorForwardVjp)
    ->ArgsProduct({{1, 8}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2)
    ->UseRealTime();
BENCHMARK(BM_Conv)->Apply(generator_layers)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ConvInputGradient)
    ->Apply(generator_layers)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

int main(int argc, char** argv) {
  // Fresh pages cost ~15 µs each here (build-notes): keep freed memory in the process.
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
