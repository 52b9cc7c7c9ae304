// The inversion's accuracy where the answer is known (not a CI test: minutes): for each seed, a
// random small generator with a shape head, a sample (known z, class, camera) rendered as the
// photo, inversion from a perturbed camera and a random z; prints mask IoU and the 3D error
// (mean vertex distance / bounding-box diagonal of the true mesh) per seed and their summary.
// Usage: reconstruction_eval [seeds=20] [init_samples=32] [iterations=50,50,50,50]
//        [--estimate] [--finalists=K] (K = 0: every candidate by the full objective)
//        [--first=S] (seeds S … S + seeds − 1, to split a run across processes)
//        [--silhouette=W] (the additional soft-IoU term at weight W) [--mask-loss=chamfer|iou|l1]
//        [--texture-loss=chamfer|l1] [--fixed-camera] [--spatial-threshold=T] (the ablations)
#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/inversion/inverter.h"
#include "core/inversion/synthetic_photo.h"
#include "core/prior/latent_sampling.h"
#include "core/render/turntable.h"
#include "geometry/template_sphere.h"
#include "tests/core/inversion/small_generator.h"

using namespace meshinv;
using namespace meshinv::inversion;

namespace {

WeakPerspectiveCamera<float> perturbed(WeakPerspectiveCamera<float> camera, std::mt19937& rng) {
  std::uniform_real_distribution<float> u(-1, 1);
  camera.scale *= 1 + 0.1f * u(rng);
  camera.tx += 0.05f * u(rng);
  camera.ty += 0.05f * u(rng);
  const Eigen::Vector3f axis = Eigen::Vector3f(u(rng), u(rng), u(rng)).normalized();
  const Eigen::Quaternionf q(camera.quaternion[0], camera.quaternion[1], camera.quaternion[2],
                             camera.quaternion[3]);
  const Eigen::Quaternionf p = Eigen::Quaternionf(Eigen::AngleAxisf(0.17f, axis)) * q;
  camera.quaternion = {p.w(), p.x(), p.y(), p.z()};
  return camera;
}

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 20;
  InversionOptions options;
  options.init_samples = argc > 2 ? std::atoi(argv[2]) : 32;
  if (argc > 3) {
    options.iterations.clear();
    std::stringstream in(argv[3]);
    for (std::string item; std::getline(in, item, ',');)
      options.iterations.push_back(std::stoi(item));
  }
  bool estimate = false;
  int first = 0;
  for (int i = 4; i < argc; ++i) {
    if (std::strcmp(argv[i], "--estimate") == 0) estimate = true;
    if (std::strncmp(argv[i], "--finalists=", 12) == 0)
      options.init_finalists = std::atoi(argv[i] + 12);
    if (std::strncmp(argv[i], "--first=", 8) == 0) first = std::atoi(argv[i] + 8);
    if (std::strncmp(argv[i], "--mask-loss=", 12) == 0) {
      loss::select_mask_loss(options.losses, loss::parse_mask_loss(argv[i] + 12),
                             loss::kChamferMaskWeight);
    }
    if (std::strncmp(argv[i], "--texture-loss=", 15) == 0) {
      loss::select_texture_loss(options.losses, loss::parse_texture_loss(argv[i] + 15),
                                loss::kChamferTexturePixelWeight);
    }
    if (std::strcmp(argv[i], "--fixed-camera") == 0) options.camera_fine_tuning = inversion::CameraFineTuning::off;
    if (std::strncmp(argv[i], "--spatial-threshold=", 20) == 0) {
      options.losses.chamfer_texture.spatial_threshold = std::atof(argv[i] + 20);
    }
  }
  // After --mask-loss, which resets the mask terms.
  for (int i = 4; i < argc; ++i) {
    if (std::strncmp(argv[i], "--silhouette=", 13) == 0) {
      options.losses.iou_mask = {true, std::atof(argv[i] + 13)};
    }
  }
  validate(options);
  std::printf(
      "| seed | mask IoU | 3D error (start) | 3D error | loss (start) | loss | loss (truth) | "
      "IoU (truth) | seconds |\n|---|---|---|---|---|---|---|---|---|\n");
  const Mesh sphere = make_template_sphere(16);
  std::vector<double> ious, errors, final_losses;
  double seconds = 0;
  for (int seed = first; seed < first + seeds; ++seed) {
    auto generator = test::small_inversion_generator(uint32_t(100 + seed));
    std::mt19937 rng{uint32_t(seed)};
    const std::int64_t class_index = seed % 5;
    const nn::Tensor z = prior::sample_latent(1, 8, uint64_t(1000 + seed), std::nullopt);
    WeakPerspectiveCamera<float> camera = render::turntable_views(12)[size_t(seed % 12)].camera;
    camera.scale = 0.55f;
    const SyntheticPhoto sample =
        render_generator_sample(*generator, z, {class_index}, camera, kInversionImageSize);
    const PreparedPhoto prepared = prepare_photo(sample.photo, sample.mask);
    const WeakPerspectiveCamera<float> start = perturbed(camera_in_crop(camera, prepared), rng);
    options.seed = uint64_t(seed);
    // The objective at the true z and camera: where the optimiser would stop if the loss had
    // its minimum at the truth.
    InversionObjective truth(*generator, sphere, options);
    truth.set_target(prepared);
    const double truth_loss =
        truth.evaluate(z, {class_index}, camera_in_crop(camera, prepared), false).terms.total;
    const double truth_iou = mask_iou(prepared.mask, truth.render_result().hard_mask);
    Inverter inverter(std::move(generator), options);
    const InversionResult r =
        inverter.invert(prepared, class_index, estimate ? std::nullopt : std::optional(start));
    const double extent =
        (sample.vertices.colwise().maxCoeff() - sample.vertices.colwise().minCoeff()).norm();
    auto error_of = [&](const MatrixX3fR& v) {
      return (v - sample.vertices).rowwise().norm().mean() / extent;
    };
    const double error = error_of(r.vertices);
    ious.push_back(r.mask_iou);
    errors.push_back(error);
    final_losses.push_back(r.final_losses.total);
    seconds += r.timings.total;
    std::printf("| %d | %.4f | %.4f | %.4f | %.4f | %.4f | %.4f | %.4f | %.2f |\n", seed,
                r.mask_iou, error_of(r.initial_vertices), error, r.initial_losses.total,
                r.final_losses.total, truth_loss, truth_iou, r.timings.total);
    std::fflush(stdout);
  }
  const long reached = std::count_if(ious.begin(), ious.end(), [](double v) { return v >= 0.9; });
  double final_loss = 0;
  for (double v : final_losses) final_loss += v;
  std::sort(ious.begin(), ious.end());
  std::sort(errors.begin(), errors.end());
  auto mean = [](const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return s / double(v.size());
  };
  std::printf(
      "\nmask IoU: mean %.4f, min %.4f, median %.4f; 3D error: mean %.4f, median %.4f, "
      "max %.4f; %ld of %zu seeds reach IoU 0.9; mean final loss %.4f; %.1f s per photo\n",
      mean(ious), ious.front(), ious[ious.size() / 2], mean(errors), errors[errors.size() / 2],
      errors.back(), reached, ious.size(), final_loss / double(ious.size()),
      seconds / double(ious.size()));
  return 0;
}
