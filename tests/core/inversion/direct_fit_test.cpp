// The no-prior baseline: its objective's gradients through the half mesh map, the texture
// logits and the camera (central differences), and the fit on a photo of a known shape.
#include "core/inversion/direct_fit.h"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/render/renderer.h"
#include "core/render/turntable.h"
#include "geometry/error.h"
#include "geometry/half_mesh_map_decoder.h"
#include "geometry/mesh_arrays.h"
#include "geometry/template_sphere.h"
#include "geometry/texture_image.h"
#include "tests/support/finite_difference.h"

using namespace meshinv;
using namespace meshinv::inversion;

namespace {

constexpr int kSize = 64;     // photo side: under 8192 points, so no Chamfer subsampling
constexpr int kTexture = 16;  // full texture side of the objective tests
constexpr int kRings = 16;

// A car-like half mesh map: radial displacement growing towards ±x (the half map's middle
// column, u = 0.5), none at the poles, and a flattening towards the poles.
PlanarMap elongated_half_map() {
  PlanarMap half(3, kDirectMeshMapSize, kDirectMeshMapSize / 2);
  for (int y = 0; y < half.height; ++y) {
    const float latitude = std::sin(float(M_PI) * y / (half.height - 1));
    for (int x = 0; x < half.width; ++x) {
      const float along = std::sin(float(M_PI) * (x + 0.5f) / half.width);
      half.at(0, y, x) = 0.6f * latitude * along * along - 0.25f * (1 - latitude);
    }
  }
  return half;
}

// A colourful full texture (3 × n × n in [−1, 1]).
PlanarMap striped_texture(int n) {
  PlanarMap texture(3, n, n);
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      texture.at(0, y, x) = std::sin(0.7f * x);
      texture.at(1, y, x) = std::cos(0.5f * y);
      texture.at(2, y, x) = 0.8f * std::sin(0.3f * float(x + y));
    }
  }
  return texture;
}

struct KnownPhoto {
  Image photo, mask;
  WeakPerspectiveCamera<float> camera;
};

// The elongated shape rendered from an oblique view, on white.
KnownPhoto known_photo(int rings) {
  const Mesh sphere = make_template_sphere(rings);
  const HalfMeshMapDecoder decoder(sphere, kDirectMeshMapSize);
  const MeshArrays mesh = extract_mesh_arrays(sphere);
  KnownPhoto known;
  known.camera = render::turntable_views(12)[1].camera;
  known.camera.scale = 0.45f;
  known.camera.tx = 0.03f;
  render::RenderSettings settings;
  settings.width = settings.height = kSize;
  render::Renderer renderer(settings);
  const PlanarMap texture = striped_texture(32);
  const render::RenderResult& r = renderer.render(
      project(known.camera, decoder.vertices(elongated_half_map()), QuaternionMode::normalized),
      mesh, texture);
  known.photo = Image(kSize, kSize, 3);
  known.mask = r.hard_mask;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const float m = r.hard_mask.at(x, y, 0);
      for (int c = 0; c < 3; ++c) {
        known.photo.at(x, y, c) = m > 0 ? image_value(r.image.at(x, y, c)) : 1.0f;
      }
    }
  }
  return known;
}

InversionOptions small_options() {
  InversionOptions options = direct_fit_inversion_options();
  options.image_size = kSize;
  return options;
}

PlanarMap random_map(int height, int width, float sigma, std::mt19937& rng) {
  std::normal_distribution<float> normal(0.0f, sigma);
  PlanarMap map(3, height, width);
  for (float& v : map.values) v = normal(rng);
  return map;
}

}  // namespace

TEST_CASE("no-prior texture logits become the generator's texture layout") {
  std::mt19937 rng(1);
  const PlanarMap logits = random_map(8, 4, 2.0f, rng);
  const PlanarMap texture = texture_of_logits(logits);
  REQUIRE(texture.width == 8);
  // Full column j + N/2 is half column j (method-reference §1.7), squashed into (−1, 1).
  for (int y = 0; y < 8; ++y) {
    for (int j = 0; j < 4; ++j) {
      CHECK(texture.at(1, y, j + 2) == doctest::Approx(std::tanh(logits.at(1, y, j))));
    }
  }
  CHECK(texture.values.cwiseAbs().maxCoeff() < 1.0f);
}

TEST_CASE("no-prior objective gradient w.r.t. the texture logits matches central differences") {
  // Geometry and camera fixed: the pixel term is a smooth function of the texture between
  // changes of the nearest target colour, and the step is far too small for one.
  const KnownPhoto known = known_photo(kRings);
  InversionOptions options = small_options();
  options.losses.chamfer_mask.enabled = false;
  DirectObjective objective(make_template_sphere(kRings), kTexture, options);
  objective.set_target(prepare_photo(known.photo, known.mask, kSize));
  const WeakPerspectiveCamera<float> camera =
      camera_in_crop(known.camera, prepare_photo(known.photo, known.mask, kSize));
  std::mt19937 rng(2);
  const PlanarMap half_map = elongated_half_map();
  PlanarMap logits = random_map(kTexture, kTexture / 2, 0.5f, rng);
  const DirectObjectiveValue value = objective.evaluate(half_map, logits, camera, true);
  REQUIRE(value.finite);
  REQUIRE(value.terms.chamfer_texture_pixel > 0);
  int checked = 0;
  std::uniform_int_distribution<Eigen::Index> pick(0, logits.values.size() - 1);
  for (int trial = 0; trial < 200 && checked < 8; ++trial) {
    const Eigen::Index i = pick(rng);
    if (std::abs(value.texture_gradient.values[i]) < 1e-4f) continue;  // an unseen texel
    const double numeric = test::central_difference(logits.values[i], 1e-3f, [&] {
      return objective.evaluate(half_map, logits, camera, false).terms.total;
    });
    CAPTURE(i);
    CHECK(numeric == doctest::Approx(value.texture_gradient.values[i]).epsilon(0.02));
    ++checked;
  }
  CHECK(checked == 8);
}

TEST_CASE(
    "no-prior objective gradient w.r.t. the half mesh map and camera matches central "
    "differences (mask and smoothness)") {
  const KnownPhoto known = known_photo(kRings);
  InversionOptions options = small_options();
  options.losses.chamfer_texture_pixel.enabled = false;
  options.losses.smoothness.weight = 1e-2;  // large enough to matter in the check
  DirectObjective objective(make_template_sphere(kRings), kTexture, options);
  const PreparedPhoto prepared = prepare_photo(known.photo, known.mask, kSize);
  objective.set_target(prepared);
  const WeakPerspectiveCamera<float> camera = camera_in_crop(known.camera, prepared);
  std::mt19937 rng(3);
  const PlanarMap logits = random_map(kTexture, kTexture / 2, 0.5f, rng);
  for (int trial = 0; trial < 3; ++trial) {
    const PlanarMap half_map = random_map(kDirectMeshMapSize, kDirectMeshMapSize / 2, 0.05f, rng);
    const PlanarMap direction = random_map(kDirectMeshMapSize, kDirectMeshMapSize / 2, 1.0f, rng);
    Eigen::Matrix<float, 7, 1> camera_direction;
    for (float& v : camera_direction) v = std::normal_distribution<float>(0.0f, 0.1f)(rng);
    const DirectObjectiveValue value = objective.evaluate(half_map, logits, camera, true);
    REQUIRE(value.finite);
    const double analytic =
        value.shape_gradient.values.cast<double>().dot(direction.values.cast<double>()) +
        value.camera_gradient.cast<double>().dot(camera_direction.cast<double>());
    const auto at = [&](float t) {
      PlanarMap moved = half_map;
      moved.values += t * direction.values;
      const auto c =
          WeakPerspectiveCamera<float>::from_vector(camera.to_vector() + t * camera_direction);
      return objective.evaluate(moved, logits, c, false).terms.total;
    };
    const float step = 1e-4f;
    const double numeric = (at(step) - at(-step)) / (2.0 * step);
    CAPTURE(trial);
    MESSAGE("analytic " << analytic << ", numeric " << numeric);
    CHECK(numeric == doctest::Approx(analytic).epsilon(0.02));
  }
}

TEST_CASE("no-prior objective gradient with the pixel term agrees with central differences") {
  // Pixels entering or leaving the hard mask change the pixel term too, and the hard mask has
  // no gradient (method-reference §4), as in the inversion objective's test: the directional
  // derivatives agree in sign always and in value up to that share.
  const KnownPhoto known = known_photo(kRings);
  DirectObjective objective(make_template_sphere(kRings), kTexture, small_options());
  const PreparedPhoto prepared = prepare_photo(known.photo, known.mask, kSize);
  objective.set_target(prepared);
  const WeakPerspectiveCamera<float> camera = camera_in_crop(known.camera, prepared);
  std::mt19937 rng(4);
  int agreeing = 0;
  for (int trial = 0; trial < 4; ++trial) {
    const PlanarMap half_map = random_map(kDirectMeshMapSize, kDirectMeshMapSize / 2, 0.05f, rng);
    const PlanarMap logits = random_map(kTexture, kTexture / 2, 0.5f, rng);
    const PlanarMap shape_direction =
        random_map(kDirectMeshMapSize, kDirectMeshMapSize / 2, 1.0f, rng);
    const PlanarMap texture_direction = random_map(kTexture, kTexture / 2, 1.0f, rng);
    const DirectObjectiveValue value = objective.evaluate(half_map, logits, camera, true);
    REQUIRE(value.finite);
    const double analytic =
        value.shape_gradient.values.cast<double>().dot(shape_direction.values.cast<double>()) +
        value.texture_gradient.values.cast<double>().dot(texture_direction.values.cast<double>());
    const auto at = [&](float t) {
      PlanarMap shape = half_map, texture = logits;
      shape.values += t * shape_direction.values;
      texture.values += t * texture_direction.values;
      return objective.evaluate(shape, texture, camera, false).terms.total;
    };
    const float step = 1e-3f;
    const double numeric = (at(step) - at(-step)) / (2.0 * step);
    MESSAGE("analytic " << analytic << ", numeric " << numeric);
    CHECK((numeric > 0) == (analytic > 0));
    if (std::abs(numeric - analytic) <= 0.1 * std::abs(analytic)) ++agreeing;
  }
  CHECK(agreeing >= 3);
}

TEST_CASE("no-prior fit deforms the template towards a known shape's silhouette reproducibly") {
  const KnownPhoto known = known_photo(31);
  InversionOptions options = small_options();
  options.iterations = {40, 20};
  DirectFitOptions direct;
  direct.texture_resolution = 32;
  DirectFitter fitter(options, direct);
  const PreparedPhoto prepared = prepare_photo(known.photo, known.mask, kSize);
  const WeakPerspectiveCamera<float> camera = camera_in_crop(known.camera, prepared);
  const InversionResult result = fitter.fit(prepare_photo(known.photo, known.mask, kSize), camera);
  CHECK(result.method == InversionMethod::no_prior);
  CHECK(result.z.size() == 0);
  REQUIRE(result.stages.size() == 2);
  CHECK(result.stages[0].losses.size() == 40);
  CHECK(result.texture.width == 32);
  CHECK(result.mesh_map.width == kDirectMeshMapSize);
  CHECK(result.vertices.rows() == 962);

  // The undeformed template's IoU under the same camera, against the fit's.
  const Mesh sphere = make_template_sphere(31);
  DirectObjective template_render(sphere, 32, options);
  template_render.set_target(prepared);
  const HalfMeshMapDecoder decoder(sphere, kDirectMeshMapSize);
  const double template_iou = mask_iou(
      prepared.mask,
      template_render.render(decoder.template_vertices(), result.texture, camera).hard_mask);
  MESSAGE("mask IoU: template " << template_iou << ", fitted " << result.mask_iou);
  CHECK(result.mask_iou > template_iou + 0.1);
  CHECK(result.mask_iou > 0.75);
  CHECK(result.final_losses.total < result.initial_losses.total);
  // The photo's mean colour is where the texture started; the fit moved the texels it sees.
  CHECK(result.texture.values.maxCoeff() - result.texture.values.minCoeff() > 0.2f);

  const InversionResult again = fitter.fit(prepare_photo(known.photo, known.mask, kSize), camera);
  CHECK(again.vertices == result.vertices);
  CHECK(again.texture.values == result.texture.values);
}

TEST_CASE("no-prior fit estimates the camera from the mask when none is given") {
  const KnownPhoto known = known_photo(16);
  InversionOptions options = small_options();
  options.iterations = {10};
  options.camera_search.refine_iterations = 10;
  DirectFitOptions direct;
  direct.texture_resolution = 16;
  direct.template_rings = 16;
  direct.texture_start = TextureStart::grey;
  DirectFitter fitter(options, direct);
  const InversionResult result =
      fitter.fit(prepare_photo(known.photo, known.mask, kSize), std::nullopt);
  REQUIRE(result.camera_estimate.has_value());
  CHECK(result.camera_estimate->hypotheses > 0);
  CHECK(result.mask_iou > 0.5);
}

TEST_CASE("no-prior fit with the camera fixed keeps the given camera and still moves the mesh") {
  const KnownPhoto known = known_photo(16);
  InversionOptions options = small_options();
  options.iterations = {6};
  options.camera_fine_tuning = inversion::CameraFineTuning::off;
  DirectFitOptions direct;
  direct.texture_resolution = 16;
  direct.template_rings = 16;
  DirectFitter fitter(options, direct);
  const WeakPerspectiveCamera<float> camera =
      camera_in_crop(known.camera, prepare_photo(known.photo, known.mask, kSize));
  const InversionResult result = fitter.fit(prepare_photo(known.photo, known.mask, kSize), camera);
  CHECK(result.camera.scale == camera.scale);
  CHECK(result.camera.tx == camera.tx);
  CHECK(result.camera.ty == camera.ty);
  CHECK((result.camera.quaternion - camera.quaternion.normalized()).cwiseAbs().maxCoeff() == 0);
  CHECK((result.vertices - result.initial_vertices).cwiseAbs().maxCoeff() > 1e-3f);
  REQUIRE(result.stages.size() == 1);
  CHECK(result.stages[0].pose_learning_rate == options.pose_learning_rates[0]);
}

TEST_CASE("a non-finite no-prior step stops its stage and restores the last finite state") {
  const KnownPhoto known = known_photo(16);
  InversionOptions options = small_options();
  options.iterations = {3, 3};
  DirectFitOptions direct;
  direct.texture_resolution = 16;
  direct.template_rings = 16;
  direct.shape_learning_rates = {1e-2f, 3e38f};  // the second stage overflows the mesh map
  DirectFitter fitter(options, direct);
  const WeakPerspectiveCamera<float> camera =
      camera_in_crop(known.camera, prepare_photo(known.photo, known.mask, kSize));
  const InversionResult result = fitter.fit(prepare_photo(known.photo, known.mask, kSize), camera);
  REQUIRE(result.stages.size() == 2);
  CHECK(result.stages[0].warning.empty());
  CHECK(result.stages[1].warning ==
        "stage 2 stopped at iteration 2: the objective or its gradient is not finite; the last "
        "finite state was restored");
  CHECK(result.stages[1].losses.size() == 1);
  REQUIRE(!result.warnings.empty());
  CHECK(result.warnings[0] == result.stages[1].warning);
  CHECK(result.vertices.allFinite());
  CHECK(std::isfinite(result.final_losses.total));
}

TEST_CASE("no-prior options and input are checked") {
  DirectFitOptions direct;
  direct.texture_resolution = 30;
  CHECK_THROWS_WITH_AS(DirectFitter(small_options(), direct), doctest::Contains("multiple of 4"),
                       Error);
  direct = DirectFitOptions();
  direct.template_rings = 20;
  CHECK_THROWS_WITH_AS(DirectFitter(small_options(), direct), doctest::Contains("16 or 31"), Error);
  direct = DirectFitOptions();
  direct.shape_learning_rates = {1e-2f};
  CHECK_THROWS_WITH_AS(DirectFitter(small_options(), direct),
                       doctest::Contains("learning rate for each"), Error);
  CHECK_THROWS_WITH_AS(parse_texture_start("white"), doctest::Contains("photo-mean or grey"),
                       Error);
  CHECK(parse_texture_start("grey") == TextureStart::grey);

  DirectFitter fitter(small_options(), DirectFitOptions());
  const KnownPhoto known = known_photo(kRings);
  WeakPerspectiveCamera<float> camera = known.camera;
  camera.scale = std::numeric_limits<float>::quiet_NaN();
  CHECK_THROWS_WITH_AS(fitter.fit(prepare_photo(known.photo, known.mask, kSize), camera),
                       doctest::Contains("not finite"), Error);
}
