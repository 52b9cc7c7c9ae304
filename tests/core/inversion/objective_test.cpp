#include "core/inversion/objective.h"

#include <doctest/doctest.h>

#include <limits>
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

// Central difference of the objective along (dz, dcamera) against the analytic gradient.
struct DirectionalCheck {
  double analytic, numeric;
};

DirectionalCheck check_direction(InversionObjective& objective, const nn::Tensor& z,
                                 const WeakPerspectiveCamera<float>& camera, std::mt19937& rng,
                                 float step) {
  std::normal_distribution<float> normal;
  Eigen::VectorXf dz(z.size());
  for (float& v : dz) v = normal(rng);
  Eigen::Matrix<float, 7, 1> dc;
  for (float& v : dc) v = 0.1f * normal(rng);
  const ObjectiveValue value = objective.evaluate(z, {1}, camera, true);
  REQUIRE(value.finite);
  const double analytic = value.z_gradient.cast<double>().dot(dz.cast<double>()) +
                          value.camera_gradient.cast<double>().dot(dc.cast<double>());
  auto at = [&](float t) {
    nn::Tensor moved = z;
    moved.flat() += t * dz;
    const auto c = WeakPerspectiveCamera<float>::from_vector(camera.to_vector() + t * dc);
    return objective.evaluate(moved, {1}, c, false).terms.total;
  };
  return {analytic, (at(step) - at(-step)) / (2.0 * step)};
}

}  // namespace

TEST_CASE(
    "objective gradient w.r.t. z and camera matches central differences (mask, latent, "
    "smoothness)") {
  auto generator = test::small_inversion_generator(3);
  const Mesh sphere = make_template_sphere(16);
  InversionOptions options;
  options.image_size = 64;
  options.losses.chamfer_texture_pixel.enabled = false;
  options.losses.smoothness.enabled = true;
  options.losses.smoothness.weight = 1e-2;  // large enough to matter in the check
  InversionObjective objective(*generator, sphere, options);
  WeakPerspectiveCamera<float> camera = render::turntable_views(12)[2].camera;
  camera.scale = 0.5f;
  const SyntheticPhoto photo = render_generator_sample(
      *generator, prior::sample_latent(1, 8, 5, std::nullopt), {1}, camera, 64);
  objective.set_target(prepare_photo(photo.photo, photo.mask, 64));
  std::mt19937 rng(4);
  for (int trial = 0; trial < 3; ++trial) {
    const nn::Tensor z = prior::sample_latent(1, 8, uint64_t(20 + trial), std::nullopt);
    const DirectionalCheck check = check_direction(objective, z, camera, rng, 1e-3f);
    CAPTURE(trial);
    CHECK(check.numeric == doctest::Approx(check.analytic).epsilon(0.02));
  }
}

TEST_CASE("objective gradient with the pixel-level texture term matches central differences") {
  // 64² images: under 8192 points per side, so the Chamfer subsets are the whole sets and the
  // objective is a deterministic function of z and the camera.
  auto generator = test::small_inversion_generator(4);
  const Mesh sphere = make_template_sphere(16);
  InversionOptions options;
  options.image_size = 64;
  InversionObjective objective(*generator, sphere, options);
  WeakPerspectiveCamera<float> camera = render::turntable_views(12)[3].camera;
  camera.scale = 0.5f;
  const SyntheticPhoto photo = render_generator_sample(
      *generator, prior::sample_latent(1, 8, 6, std::nullopt), {1}, camera, 64);
  objective.set_target(prepare_photo(photo.photo, photo.mask, 64));
  std::mt19937 rng(5);
  int agreeing = 0;
  for (int trial = 0; trial < 4; ++trial) {
    const nn::Tensor z = prior::sample_latent(1, 8, uint64_t(40 + trial), std::nullopt);
    const DirectionalCheck check = check_direction(objective, z, camera, rng, 1e-3f);
    MESSAGE("analytic " << check.analytic << ", numeric " << check.numeric);
    // Pixels entering or leaving the hard mask change the objective too, and neither the
    // reference nor we differentiate that (the hard mask has no gradient, method-reference §4):
    // the directional derivatives agree in sign always and in value up to that share.
    CHECK((check.numeric > 0) == (check.analytic > 0));
    if (std::abs(check.numeric - check.analytic) <= 0.1 * std::abs(check.analytic)) ++agreeing;
  }
  CHECK(agreeing >= 3);
}

TEST_CASE("objective needs a target and reports non-finite vertices") {
  auto generator = test::small_inversion_generator(5);
  InversionOptions options;
  options.image_size = 64;
  InversionObjective objective(*generator, make_template_sphere(16), options);
  const nn::Tensor z = prior::sample_latent(1, 8, 1, std::nullopt);
  CHECK_THROWS_AS(objective.evaluate(z, {1}, {}, false), Error);
  WeakPerspectiveCamera<float> camera;
  camera.scale = 0.5f;
  const SyntheticPhoto photo = render_generator_sample(*generator, z, {1}, camera, 64);
  objective.set_target(prepare_photo(photo.photo, photo.mask, 64));
  camera.scale = std::numeric_limits<float>::infinity();
  CHECK_FALSE(objective.evaluate(z, {1}, camera, true).finite);
}

TEST_CASE("objective evaluate_shape gives evaluate's texture-free terms from the mesh branch") {
  auto generator = test::small_inversion_generator(8);
  const Mesh sphere = make_template_sphere(16);
  InversionOptions options;
  options.image_size = 64;
  options.losses.smoothness.enabled = true;
  InversionObjective objective(*generator, sphere, options);
  WeakPerspectiveCamera<float> camera = render::turntable_views(12)[3].camera;
  camera.scale = 0.5f;
  const SyntheticPhoto photo = render_generator_sample(
      *generator, prior::sample_latent(1, 8, 6, std::nullopt), {2}, camera, 64);
  objective.set_target(prepare_photo(photo.photo, photo.mask, 64));
  const nn::Tensor z = prior::sample_latent(1, 8, 7, std::nullopt);
  const LossTerms full = objective.evaluate(z, {2}, camera, false).terms;
  const MatrixX3fR full_vertices = objective.vertices();
  const LossTerms shape = objective.evaluate_shape(z, {2}, camera);
  CHECK(objective.vertices() == full_vertices);
  CHECK(shape.chamfer_mask == full.chamfer_mask);
  CHECK(shape.latent == full.latent);
  CHECK(shape.smoothness == full.smoothness);
  CHECK(shape.chamfer_texture_pixel == 0);
  CHECK(full.chamfer_texture_pixel > 0);
  const loss::LossOptions& w = options.losses;
  CHECK(shape.total ==
        doctest::Approx(w.chamfer_mask.weight * full.chamfer_mask + w.latent.weight * full.latent +
                        w.smoothness.weight * full.smoothness));
  CHECK(full.total == doctest::Approx(shape.total + full.chamfer_texture_pixel));
}
