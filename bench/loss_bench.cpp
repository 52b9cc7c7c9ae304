// Inversion losses, forward + backward:
// - the pixel-level Chamfer texture loss at 8192 × 8192 points (the reference's resolution),
//   against the PyTorch CPU formulation in bench/loss_torch_peer.py, which times the reference's
//   full distance matrix + min on the same points in the same run;
// - the same through images (mask → points, bilinear sampling and its adjoint), the Chamfer mask
//   loss at 482 vertices × a 256² mask, and the feature-level loss on 64² × 256 features.
// Run: build/bench/loss_bench  (docs/performance.md has the figures)
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "core/loss/chamfer_mask.h"
#include "core/loss/chamfer_texture.h"
#include "core/loss/chamfer_texture_feature.h"
#include "core/loss/chamfer_texture_pixel.h"

using namespace meshinv;
using namespace meshinv::loss;

namespace {

// `count` points on the corner grid of a 256² image with random colours in [−1, 1].
TexturePoints random_points(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> pixel(0, 255);
  std::uniform_real_distribution<double> colour(-1.0, 1.0);
  TexturePoints p{Eigen::MatrixX2d(count, 2), Eigen::MatrixXd(count, 3)};
  for (int i = 0; i < count; ++i) {
    p.positions(i, 0) = pixel(rng) / 128.0 - 1;
    p.positions(i, 1) = -(pixel(rng) / 128.0 - 1);
    for (int c = 0; c < 3; ++c) p.attributes(i, c) = colour(rng);
  }
  return p;
}

ChamferTextureSettings settings_with_threads(int threads) {
  ChamferTextureSettings s;
  s.threads = threads;
  return s;
}

void BM_ChamferTexturePixel8192(benchmark::State& state) {
  const TexturePoints prediction = random_points(8192, 1), target = random_points(8192, 2);
  ChamferTexture chamfer(settings_with_threads(int(state.range(0))), 1234);
  for (auto _ : state) {
    benchmark::DoNotOptimize(chamfer.evaluate(prediction, target, kPredictionToTarget).value);
  }
}
BENCHMARK(BM_ChamferTexturePixel8192)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// A disc of radius `radius` (NDC) at `centre` as a 256² mask.
Image disc_mask(double cx, double cy, double radius) {
  Image mask(256, 256, 1);
  for (int y = 0; y < 256; ++y) {
    for (int x = 0; x < 256; ++x) {
      const double px = (2 * x + 1) / 256.0 - 1, py = 1 - (2 * y + 1) / 256.0;
      mask.at(x, y, 0) = std::hypot(px - cx, py - cy) < radius ? 1.0f : 0.0f;
    }
  }
  return mask;
}

Image random_image(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> colour(-1.0f, 1.0f);
  Image image(256, 256, 3);
  for (float& v : image.pixels) v = colour(rng);
  return image;
}

// Target ~24k pixels, render ~17k: both sides subsampled to 8192, as with a large bird.
void BM_ChamferTexturePixelImages(benchmark::State& state) {
  const Image target_mask = disc_mask(0.05, 0.0, 0.7), rendered_mask = disc_mask(-0.05, 0.1, 0.6);
  const Image target = random_image(3), rendered = random_image(4);
  ChamferTexturePixel loss(target, target_mask, settings_with_threads(int(state.range(0))), 1234);
  Image gradient;
  for (auto _ : state) benchmark::DoNotOptimize(loss.evaluate(rendered, rendered_mask, &gradient));
}
BENCHMARK(BM_ChamferTexturePixelImages)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_ChamferMask(benchmark::State& state) {
  ChamferMask loss(disc_mask(0.0, 0.0, 0.7), int(state.range(0)));
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> uniform(-0.8f, 0.8f);
  MatrixX3fR ndc(482, 3);
  for (float& v : ndc.reshaped()) v = uniform(rng);
  for (auto _ : state) benchmark::DoNotOptimize(loss.evaluate(ndc).value);
}
BENCHMARK(BM_ChamferMask)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

PlanarMap random_features(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  PlanarMap map(256, 64, 64);
  for (float& v : map.values) v = uniform(rng);
  return map;
}

void BM_ChamferTextureFeature(benchmark::State& state) {
  ChamferTextureFeature loss(random_features(6), disc_mask(0.05, 0.0, 0.7),
                             settings_with_threads(int(state.range(0))), 1234);
  const PlanarMap features = random_features(7);
  const Image rendered_mask = disc_mask(-0.05, 0.1, 0.6);
  PlanarMap gradient;
  for (auto _ : state) {
    benchmark::DoNotOptimize(loss.evaluate(features, rendered_mask, &gradient).value);
  }
}
BENCHMARK(BM_ChamferTextureFeature)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
