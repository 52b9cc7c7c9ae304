#include "core/inversion/inverter.h"

#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <memory>
#include <numeric>
#include <random>

#include "core/inversion/synthetic_photo.h"
#include "core/prior/latent_sampling.h"
#include "core/render/turntable.h"
#include "geometry/error.h"
#include "geometry/template_sphere.h"
#include "tests/core/inversion/small_generator.h"

using namespace meshinv;
using namespace meshinv::inversion;

namespace {

constexpr int kClass = 2;

// A photo of a known sample from a known camera (azimuth 30° from the canonical pose).
struct Sample {
  Image photo, mask;
  MatrixX3fR vertices;
  WeakPerspectiveCamera<float> camera;
};

Sample render_sample(prior::Generator& generator, const nn::Tensor& z) {
  Sample sample;
  sample.camera = render::turntable_views(12)[1].camera;
  sample.camera.scale = 0.55f;
  sample.camera.tx = 0.06f;
  sample.camera.ty = -0.04f;
  SyntheticPhoto photo =
      render_generator_sample(generator, z, {kClass}, sample.camera, kInversionImageSize);
  sample.photo = std::move(photo.photo);
  sample.mask = std::move(photo.mask);
  sample.vertices = std::move(photo.vertices);
  return sample;
}

// 128² renders: under 8192 Chamfer points per side, a quarter of the reference's pixels.
InversionOptions fast_options() {
  InversionOptions options;
  options.image_size = 128;
  options.init_samples = 8;
  options.iterations = {20, 20, 10, 10};
  options.refinement.iterations = 0;  // the paper's method: these tests check the latent stages
  // The reference's tuning of a given camera: the tests start from perturbed cameras.
  options.camera_fine_tuning = CameraFineTuning::on;
  return options;
}

double mean_vertex_error(const MatrixX3fR& a, const MatrixX3fR& b) {
  return (a - b).rowwise().norm().mean();
}

WeakPerspectiveCamera<float> perturbed(WeakPerspectiveCamera<float> camera) {
  camera.scale *= 1.1f;
  camera.tx += 0.05f;
  camera.ty -= 0.04f;
  const Eigen::Quaternionf q(camera.quaternion[0], camera.quaternion[1], camera.quaternion[2],
                             camera.quaternion[3]);
  const Eigen::Quaternionf tilt(Eigen::AngleAxisf(0.17f, Eigen::Vector3f(1, 1, 0).normalized()));
  const Eigen::Quaternionf p = tilt * q;
  camera.quaternion = {p.w(), p.x(), p.y(), p.z()};
  return camera;
}

}  // namespace

TEST_CASE("inversion of a generator sample from a perturbed camera and random z recovers it") {
  auto generator = test::small_inversion_generator(5);
  const nn::Tensor true_z = prior::sample_latent(1, 8, 77, std::nullopt);
  const Sample sample = render_sample(*generator, true_z);
  const PreparedPhoto prepared = prepare_photo(sample.photo, sample.mask);
  const WeakPerspectiveCamera<float> start = perturbed(camera_in_crop(sample.camera, prepared));

  Inverter inverter(std::move(generator), fast_options());
  const InversionResult result = inverter.invert(
      prepare_photo(sample.photo, sample.mask, inverter.options().image_size), kClass, start);
  const double extent =
      (sample.vertices.colwise().maxCoeff() - sample.vertices.colwise().minCoeff()).norm();
  const double error = mean_vertex_error(result.vertices, sample.vertices) / extent;
  const double start_error = mean_vertex_error(result.initial_vertices, sample.vertices) / extent;
  MESSAGE("mask IoU " << result.mask_iou << ", mean vertex error " << start_error << " -> " << error
                      << " of the bounding-box diagonal, loss " << result.initial_losses.total
                      << " -> " << result.final_losses.total);
  CHECK(result.mask_iou >= 0.9);
  CHECK(error < 0.08);
  CHECK(error < 0.75 * start_error);
  CHECK(result.final_losses.total < result.initial_losses.total);
  CHECK(result.warnings.size() == 1);  // the feature term is off (no VGG weights)
  REQUIRE(result.stages.size() == 4);
  CHECK(result.stages[0].losses.size() == 20);
}

TEST_CASE("inversion is bit-identical for the same seed and differs for another") {
  const nn::Tensor true_z = prior::sample_latent(1, 8, 78, std::nullopt);
  auto generator = test::small_inversion_generator(6);
  const Sample sample = render_sample(*generator, true_z);
  InversionOptions options = fast_options();
  options.iterations = {5, 5};
  Inverter inverter(std::move(generator), options);
  const InversionResult a =
      inverter.invert(prepare_photo(sample.photo, sample.mask, inverter.options().image_size),
                      kClass, sample.camera);
  const InversionResult b =
      inverter.invert(prepare_photo(sample.photo, sample.mask, inverter.options().image_size),
                      kClass, sample.camera);
  Inverter fresh(test::small_inversion_generator(6), options);
  const InversionResult c = fresh.invert(
      prepare_photo(sample.photo, sample.mask, fresh.options().image_size), kClass, sample.camera);
  CHECK(a.vertices == b.vertices);
  CHECK(a.vertices == c.vertices);
  CHECK(a.texture.values == c.texture.values);
  CHECK(a.camera.to_vector() == c.camera.to_vector());
  options.seed = 99;
  Inverter other(test::small_inversion_generator(6), options);
  const InversionResult d = other.invert(
      prepare_photo(sample.photo, sample.mask, other.options().image_size), kClass, sample.camera);
  CHECK(a.vertices != d.vertices);
}

TEST_CASE(
    "z screening keeps the best candidates by the mask and latent terms for the full objective") {
  const nn::Tensor true_z = prior::sample_latent(1, 8, 80, std::nullopt);
  auto reference = test::small_inversion_generator(9);
  const Sample sample = render_sample(*reference, true_z);
  InversionOptions options = fast_options();
  options.init_samples = 12;
  options.iterations = {0};
  // The candidates' scores, as the inverter draws them.
  const Mesh sphere = make_template_sphere(16);
  InversionObjective objective(*reference, sphere, options);
  const PreparedPhoto prepared = prepare_photo(sample.photo, sample.mask, options.image_size);
  objective.set_target(prepared);
  const WeakPerspectiveCamera<float> camera = camera_in_crop(sample.camera, prepared);
  const nn::Tensor candidates = prior::sample_latent(12, 8, options.seed, std::nullopt);
  std::vector<double> shape_score, full_score;
  nn::Tensor z(1, 8);
  for (int k = 0; k < 12; ++k) {
    z.flat() = Eigen::Map<const Eigen::VectorXf>(candidates.sample(k), 8);
    shape_score.push_back(objective.evaluate_shapes(z, {kClass}, camera)[0].total);
    full_score.push_back(objective.evaluate(z, {kClass}, camera, false).terms.total);
  }
  std::vector<int> order(12);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return shape_score[size_t(a)] < shape_score[size_t(b)]; });
  const auto best_of = [&](int count) {
    int best = order[0];
    for (int i = 1; i < count; ++i) {
      if (full_score[size_t(order[size_t(i)])] < full_score[size_t(best)]) best = order[size_t(i)];
    }
    return Eigen::Map<const Eigen::VectorXf>(candidates.sample(best), 8).eval();
  };
  for (const int finalists : {2, 0}) {
    CAPTURE(finalists);
    options.init_finalists = finalists;
    Inverter inverter(test::small_inversion_generator(9), options);
    const InversionResult r = inverter.invert(
        prepare_photo(sample.photo, sample.mask, inverter.options().image_size), kClass, camera);
    CHECK(r.init_finalists == (finalists == 0 ? 12 : 2));
    CHECK(r.z.flat() == best_of(r.init_finalists));
  }
  // Screening needs to change the choice somewhere for this check to mean anything.
  CHECK(best_of(2) != best_of(12));
}

TEST_CASE("camera estimated from the mask alone fits the silhouette") {
  auto generator = test::small_inversion_generator(7);
  const nn::Tensor true_z = prior::sample_latent(1, 8, 79, std::nullopt);
  const Sample sample = render_sample(*generator, true_z);
  InversionOptions options = fast_options();
  options.init_samples = 4;
  options.iterations = {10, 10};
  options.camera_fine_tuning = CameraFineTuning::automatic;
  Inverter inverter(std::move(generator), options);
  const InversionResult result =
      inverter.invert(prepare_photo(sample.photo, sample.mask, inverter.options().image_size),
                      kClass, std::nullopt);
  REQUIRE(result.camera_estimate);
  // By default an estimated camera is fine-tuned through the stages.
  CHECK(result.camera_fine_tuned);
  CHECK((result.camera.to_vector() - result.initial_camera.to_vector()).norm() > 1e-4f);
  MESSAGE("estimated camera: " << result.camera_estimate->hypotheses << " hypotheses, mask loss "
                               << result.camera_estimate->search_loss << " -> "
                               << result.camera_estimate->refined_loss << ", final IoU "
                               << result.mask_iou);
  CHECK(result.camera_estimate->hypotheses == 12 * 3 * 3);
  CHECK(result.camera_estimate->refined_loss <= result.camera_estimate->search_loss);
  CHECK(result.mask_iou >= 0.85);
}

TEST_CASE("a non-finite step stops its stage and restores the last finite state") {
  auto generator = test::small_inversion_generator(8);
  const nn::Tensor true_z = prior::sample_latent(1, 8, 80, std::nullopt);
  const Sample sample = render_sample(*generator, true_z);
  InversionOptions options = fast_options();
  options.iterations = {3, 3};
  options.latent_learning_rates = {1e-2f, 3e38f};  // the second stage overflows z
  Inverter inverter(std::move(generator), options);
  const InversionResult result =
      inverter.invert(prepare_photo(sample.photo, sample.mask, inverter.options().image_size),
                      kClass, sample.camera);
  REQUIRE(result.stages.size() == 2);
  CHECK(result.stages[0].warning.empty());
  CHECK(result.stages[1].warning.find("not finite") != std::string::npos);
  CHECK(result.stages[1].losses.size() < 3);
  CHECK(result.vertices.allFinite());
  CHECK(std::isfinite(result.final_losses.total));
}

TEST_CASE("inversion rejects a missing or out-of-range class and bad options") {
  auto generator = test::small_inversion_generator(9);
  const Sample sample = render_sample(*generator, prior::sample_latent(1, 8, 81, std::nullopt));
  Inverter inverter(std::move(generator), fast_options());
  CHECK_THROWS_WITH_AS(
      inverter.invert(prepare_photo(sample.photo, sample.mask, inverter.options().image_size),
                      std::nullopt, std::nullopt),
      doctest::Contains("class-conditional"), Error);
  CHECK_THROWS_WITH_AS(
      inverter.invert(prepare_photo(sample.photo, sample.mask, inverter.options().image_size), 5,
                      std::nullopt),
      doctest::Contains("out of range"), Error);
  InversionOptions options;
  options.iterations = {1, 1, 1, 1, 1};
  CHECK_THROWS_WITH_AS(Inverter(test::small_inversion_generator(9), options),
                       doctest::Contains("1 to 4 stages"), Error);
  options = InversionOptions();
  options.losses.iou_mask = {true, -1.0};
  CHECK_THROWS_WITH_AS(Inverter(test::small_inversion_generator(9), options),
                       doctest::Contains("iou_mask"), Error);
}

TEST_CASE("the inverter sets the generator's products to the resolved precision") {
  InversionOptions options = fast_options();
  const auto precision_of = [&options] {
    return Inverter(test::small_inversion_generator(9), options).generator().precision();
  };
  CHECK(precision_of() == nn::resolve_precision(nn::PrecisionRequest::automatic));
  options.precision = nn::PrecisionRequest::fp32;
  CHECK(precision_of() == nn::Precision::fp32);
  options.precision = nn::PrecisionRequest::bf16;
  if (nn::bf16_products_available()) {
    CHECK(precision_of() == nn::Precision::bf16);
  } else {
    CHECK_THROWS_WITH_AS(precision_of(), doctest::Contains("AVX512_BF16"), Error);
  }
}

TEST_CASE("mask IoU is intersection over union of the two masks") {
  Image a(4, 1, 1), b(4, 1, 1);
  a.pixels = {1, 1, 0, 0};
  b.pixels = {0, 1, 1, 0};
  CHECK(mask_iou(a, b) == doctest::Approx(1.0 / 3));
  CHECK(mask_iou(a, a) == 1.0);
  CHECK_THROWS_AS(mask_iou(a, Image(3, 1, 1)), Error);
}

TEST_CASE("inversion keeps a given camera, fixed or by default, and still moves z") {
  const Sample sample = render_sample(*test::small_inversion_generator(6),
                                      prior::sample_latent(1, 8, 78, std::nullopt));
  const PreparedPhoto prepared = prepare_photo(sample.photo, sample.mask);
  const WeakPerspectiveCamera<float> start = perturbed(camera_in_crop(sample.camera, prepared));
  for (const CameraFineTuning policy : {CameraFineTuning::off, CameraFineTuning::automatic}) {
    CAPTURE(camera_fine_tuning_name(policy));
    InversionOptions options = fast_options();
    options.init_samples = 2;
    options.iterations = {3, 2};
    options.camera_fine_tuning = policy;
    options.losses.iou_mask = {true, 5.0};  // the silhouette term goes through the loop too
    options.refinement.iterations = 3;      // the refinement keeps it too
    Inverter inverter(test::small_inversion_generator(6), options);
    const InversionResult result = inverter.invert(
        prepare_photo(sample.photo, sample.mask, inverter.options().image_size), kClass, start);
    CHECK_FALSE(result.camera_fine_tuned);
    Eigen::Vector4f rotation = start.quaternion;
    rotation.normalize();
    CHECK(result.camera.scale == start.scale);
    CHECK(result.camera.tx == start.tx);
    CHECK(result.camera.ty == start.ty);
    CHECK((result.camera.quaternion - rotation).norm() < 1e-6f);
    CHECK(result.final_losses.iou_mask > 0);
    CHECK(result.stages[0].losses.front().total != result.final_losses.total);
  }
}
