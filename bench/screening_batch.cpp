// The z screening's cost by batch size (issue 23): the inversion screens its candidates by the
// texture-free terms from the generator's mesh branch (InversionObjective::evaluate_shapes). This
// times the whole screening of N candidates (process CPU, repeated, minimum) in batches of each
// size B given, and checks that every batch size gives the same scores as batch 1, bit for bit,
// and the same finalists. The photo is a real one (default: the README's), the model a file
// (default: the bundled prior), the camera the photo's bounding-box fit on the mean shape.
// Usage: screening_batch MODEL PHOTO MASK [candidates=500] [batches=1,2,4,8,16,32,64]
//        [repeats=3] [finalists=10]
#include <malloc.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include "core/inversion/camera_estimation.h"
#include "core/inversion/objective.h"
#include "core/prior/generator_file.h"
#include "core/prior/latent_sampling.h"
#include "geometry/image_io.h"
#include "geometry/template_sphere.h"

using namespace meshinv;
using namespace meshinv::inversion;

namespace {

std::vector<int> parse_list(const std::string& text) {
  std::vector<int> values;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) values.push_back(std::stoi(item));
  return values;
}

// The screening scores of every candidate, `batch` codes per mesh-branch forward.
std::vector<double> screen(InversionObjective& objective, const nn::Tensor& candidates, int batch,
                           const WeakPerspectiveCamera<float>& camera) {
  const int count = candidates.n(), dim = candidates.c();
  std::vector<double> scores;
  nn::Tensor codes;
  for (int first = 0; first < count; first += batch) {
    const int n = std::min(batch, count - first);
    codes.resize(n, dim);
    std::copy_n(candidates.sample(first), size_t(n) * size_t(dim), codes.data());
    for (const LossTerms& terms : objective.evaluate_shapes(codes, {}, camera)) {
      scores.push_back(terms.total);
    }
  }
  return scores;
}

// Process CPU seconds of the mesh-branch forwards alone over every candidate, `batch` at a time.
double mesh_branch_cpu(prior::Generator& generator, const nn::Tensor& candidates, int batch) {
  const int count = candidates.n(), dim = candidates.c();
  nn::Tensor codes;
  const Stopwatch watch;
  for (int first = 0; first < count; first += batch) {
    const int n = std::min(batch, count - first);
    codes.resize(n, dim);
    std::copy_n(candidates.sample(first), size_t(n) * size_t(dim), codes.data());
    generator.forward_mesh(codes, {});
  }
  return watch.cpu();
}

double max_relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0;
  for (size_t k = 0; k < a.size(); ++k) {
    worst = std::max(worst, std::abs(a[k] - b[k]) / std::max(std::abs(b[k]), 1e-30));
  }
  return worst;
}

std::vector<int> best(const std::vector<double>& scores, int finalists) {
  std::vector<int> order(scores.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return scores[size_t(a)] < scores[size_t(b)]; });
  order.resize(size_t(std::min<int>(finalists, int(order.size()))));
  return order;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr,
                 "usage: screening_batch MODEL PHOTO MASK [candidates] [batches] "
                 "[repeats] [finalists]\n");
    return 2;
  }
  mallopt(M_MMAP_MAX, 0);  // as meshinv does at start-up (tools/meshinv.cpp)
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  const int count = argc > 4 ? std::atoi(argv[4]) : kInitSamples;
  const std::vector<int> batches = parse_list(argc > 5 ? argv[5] : "1,2,4,8,16,32,64");
  const int repeats = argc > 6 ? std::atoi(argv[6]) : 3;
  const int finalists = argc > 7 ? std::atoi(argv[7]) : kInitFinalists;

  std::unique_ptr<prior::Generator> generator = prior::load_generator(argv[1]);
  generator->set_training(false);
  const prior::GeneratorConfig& config = generator->config();
  if (config.class_count > 0) {
    std::fprintf(stderr, "screening_batch: an unconditional model is expected\n");
    return 2;
  }
  const Mesh sphere = make_template_sphere(config.template_rings);
  InversionOptions options;
  InversionObjective objective(*generator, sphere, options);
  const PreparedPhoto photo = prepare_photo(read_image(argv[2]), read_image(argv[3]));
  objective.set_target(photo);
  nn::Tensor zero(1, config.latent_dim);
  zero.set_zero();
  CameraSearchOptions search;
  search.refine_iterations = 0;  // a plausible camera is enough to rank the candidates
  const WeakPerspectiveCamera<float> camera =
      estimate_camera(objective.shape_of(zero, {}), objective.mask_loss(), search,
                      options.quaternion_mode)
          .camera;
  const nn::Tensor candidates =
      prior::sample_latent(count, config.latent_dim, options.seed, std::nullopt);

  const std::vector<double> reference = screen(objective, candidates, 1, camera);
  std::printf(
      "| batch | screening CPU s (min of %d) | ms / candidate | vs first | mesh branch alone, CPU "
      "s | scores vs batch 1 (max relative difference) | the %d finalists |\n"
      "|---|---|---|---|---|---|---|\n",
      repeats, finalists);
  double first_cpu = 0;
  for (const int batch : batches) {
    double cpu = 1e300, mesh_cpu = 1e300;
    std::vector<double> scores;
    for (int r = 0; r < repeats; ++r) {
      const Stopwatch watch;
      scores = screen(objective, candidates, batch, camera);
      cpu = std::min(cpu, watch.cpu());
      mesh_cpu = std::min(mesh_cpu, mesh_branch_cpu(*generator, candidates, batch));
    }
    if (first_cpu == 0) first_cpu = cpu;
    std::printf("| %d | %.3f | %.3f | %.3f | %.3f | %s (%.1e) | %s |\n", batch, cpu,
                1e3 * cpu / count, cpu / first_cpu, mesh_cpu,
                scores == reference ? "identical" : "differ",
                max_relative_difference(scores, reference),
                best(scores, finalists) == best(reference, finalists) ? "same" : "differ");
  }
  return 0;
}
