#include "core/inversion/objective.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <random>

#include "core/inversion/direct_objective.h"
#include "core/inversion/synthetic_photo.h"
#include "core/loss/silhouette_baselines.h"
#include "core/loss/texture_l1.h"
#include "core/prior/latent_sampling.h"
#include "core/render/turntable.h"
#include "geometry/error.h"
#include "geometry/template_sphere.h"
#include "tests/core/inversion/small_generator.h"
#include "tests/core/loss/random_vgg.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::inversion;

namespace {

// Central difference of the objective along (dz, dcamera) against the analytic gradient.
struct DirectionalCheck {
  double analytic, numeric;
};

DirectionalCheck check_direction(InversionObjective& objective, const nn::Tensor& z,
                                 const WeakPerspectiveCamera<float>& camera, std::mt19937& rng,
                                 float step, bool move_camera = true) {
  std::normal_distribution<float> normal;
  Eigen::VectorXf dz(z.size());
  for (float& v : dz) v = normal(rng);
  Eigen::Matrix<float, 7, 1> dc;
  for (float& v : dc) v = move_camera ? 0.1f * normal(rng) : 0.0f;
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
  // objective is a deterministic function of z and the camera. The reference's term, render →
  // photo (the reverse direction: the tests after "fixed_shape" below).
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

TEST_CASE("objective evaluate_shapes gives evaluate's texture-free terms from the mesh branch") {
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
  const LossTerms shape = objective.evaluate_shapes(z, {2}, camera)[0];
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
  CHECK(full.chamfer_texture_pixel_reverse == 0);  // ours, off by default
  CHECK(full.total == doctest::Approx(shape.total + full.chamfer_texture_pixel));

  // Several codes in one batch score as each alone, up to the batched products' rounding.
  const nn::Tensor codes = prior::sample_latent(3, 8, 9, std::nullopt);
  const std::vector<std::int64_t> classes = {2, 0, 1};
  const std::vector<LossTerms> batch = objective.evaluate_shapes(codes, classes, camera);
  REQUIRE(batch.size() == 3);
  nn::Tensor one(1, 8);
  for (int k = 0; k < 3; ++k) {
    one.flat() = Eigen::Map<const Eigen::VectorXf>(codes.sample(k), 8);
    const LossTerms alone = objective.evaluate_shapes(one, {classes[size_t(k)]}, camera)[0];
    CHECK(batch[size_t(k)].total == doctest::Approx(alone.total).epsilon(1e-5));
    CHECK(batch[size_t(k)].latent == doctest::Approx(alone.latent).epsilon(1e-6));
  }
}

namespace {

// The objective of `options` on a 64² sample of a small generator, for the gradient checks.
struct ObjectiveFixture {
  std::unique_ptr<prior::Generator> generator;
  Mesh sphere = make_template_sphere(16);
  WeakPerspectiveCamera<float> camera;
  std::optional<InversionObjective> objective;

  ObjectiveFixture(uint32_t seed, const InversionOptions& options)
      : generator(test::small_inversion_generator(seed)) {
    camera = render::turntable_views(12)[size_t(seed % 12)].camera;
    camera.scale = 0.5f;
    objective.emplace(*generator, sphere, options);
    const SyntheticPhoto photo = render_generator_sample(
        *generator, prior::sample_latent(1, 8, seed + 1, std::nullopt), {1}, camera, 64);
    objective->set_target(prepare_photo(photo.photo, photo.mask, 64));
  }
};

InversionOptions small_options() {
  InversionOptions options;
  options.image_size = 64;
  return options;
}

}  // namespace

TEST_CASE("objective gradient with a soft-silhouette mask term matches central differences") {
  // For the IoU and L1 baselines replacing the Chamfer mask loss, and for the soft IoU as the
  // additional silhouette term next to it. The soft silhouette is smooth in the vertices except
  // where a face's grown bounding box (the soft pass's kSoftBoxExpansion, kaolin's too) starts or
  // stops holding a pixel: its factor exp(−σ·0.02²) ≈ 0.06 appears or vanishes there, which the
  // gradient does not see (nor does the reference's autograd). Where few box edges sweep pixels
  // the derivatives agree within 3 %; the sign always.
  struct Variant {
    const char* name;
    loss::MaskLoss mask;
    double silhouette_weight;
  };
  for (const Variant& variant :
       {Variant{"iou", loss::MaskLoss::iou, 0.0}, Variant{"l1", loss::MaskLoss::l1, 0.0},
        Variant{"chamfer + soft IoU", loss::MaskLoss::chamfer, 5.0}}) {
    InversionOptions options = small_options();
    options.losses.chamfer_texture_pixel.enabled = false;
    loss::select_mask_loss(options.losses, variant.mask, loss::kChamferMaskWeight);
    if (variant.silhouette_weight > 0) options.losses.iou_mask = {true, variant.silhouette_weight};
    ObjectiveFixture fixture(11, options);
    std::mt19937 rng(12);
    int agreeing = 0;
    for (int trial = 0; trial < 4; ++trial) {
      const nn::Tensor z = prior::sample_latent(1, 8, uint64_t(60 + trial), std::nullopt);
      const DirectionalCheck check =
          check_direction(*fixture.objective, z, fixture.camera, rng, 2e-4f);
      MESSAGE(std::string(variant.name)
              << ": analytic " << check.analytic << ", numeric " << check.numeric);
      CHECK((check.numeric > 0) == (check.analytic > 0));
      if (std::abs(check.numeric - check.analytic) <= 0.03 * std::abs(check.analytic)) ++agreeing;
    }
    CHECK(agreeing >= 3);
    const LossTerms terms =
        fixture.objective
            ->evaluate(prior::sample_latent(1, 8, 60, std::nullopt), {1}, fixture.camera, false)
            .terms;
    const double silhouette = variant.mask == loss::MaskLoss::l1 ? terms.l1_mask : terms.iou_mask;
    CHECK(silhouette > 0);
    CHECK((terms.chamfer_mask > 0) == (variant.mask == loss::MaskLoss::chamfer));
  }
}

TEST_CASE("objective gradient with the L1 texture baseline matches central differences") {
  InversionOptions options = small_options();
  loss::select_texture_loss(options.losses, loss::TextureLoss::l1, 1.0);
  ObjectiveFixture fixture(13, options);
  std::mt19937 rng(14);
  int agreeing = 0;
  for (int trial = 0; trial < 8; ++trial) {
    const nn::Tensor z = prior::sample_latent(1, 8, uint64_t(70 + trial), std::nullopt);
    const DirectionalCheck check =
        check_direction(*fixture.objective, z, fixture.camera, rng, 1e-3f);
    MESSAGE("analytic " << check.analytic << ", numeric " << check.numeric);
    // As for the Chamfer texture term: pixels entering or leaving the hard mask are not
    // differentiated (method-reference §4); for a pixel-aligned L1 their jumps weigh more (a
    // pixel goes from background 0 to a colour against the target's), so fewer directions
    // agree within 10 % (5 of 8 here), all in sign.
    CHECK((check.numeric > 0) == (check.analytic > 0));
    if (std::abs(check.numeric - check.analytic) <= 0.1 * std::abs(check.analytic)) ++agreeing;
  }
  CHECK(agreeing >= 5);
  const LossTerms terms =
      fixture.objective
          ->evaluate(prior::sample_latent(1, 8, 70, std::nullopt), {1}, fixture.camera, false)
          .terms;
  CHECK(terms.l1_texture > 0);
  CHECK(terms.chamfer_texture_pixel == 0);
}

TEST_CASE("objective: the baselines' values are the loss functions' on the render") {
  InversionOptions options = small_options();
  loss::select_mask_loss(options.losses, loss::MaskLoss::l1, 3.0);
  options.losses.iou_mask = {true, 2.0};
  loss::select_texture_loss(options.losses, loss::TextureLoss::l1, 0.5);
  ObjectiveFixture fixture(15, options);
  const nn::Tensor z = prior::sample_latent(1, 8, 80, std::nullopt);
  const LossTerms terms = fixture.objective->evaluate(z, {1}, fixture.camera, false).terms;
  const render::RenderResult& r = fixture.objective->render_result();
  REQUIRE(r.soft_mask.pixels.size() == 64u * 64u);
  // The target as the objective sees it: the prepared sample photo.
  const SyntheticPhoto photo = render_generator_sample(
      *fixture.generator, prior::sample_latent(1, 8, 16, std::nullopt), {1}, fixture.camera, 64);
  const PreparedPhoto target = prepare_photo(photo.photo, photo.mask, 64);
  Image signed_target = target.image;
  for (float& v : signed_target.pixels) v = 2 * v - 1;
  const double iou = loss::iou_mask_loss(r.soft_mask, target.mask).value;
  const double l1 = loss::l1_mask_loss(r.soft_mask, target.mask).value;
  const double texture = loss::l1_texture_loss(r.image, signed_target, target.mask).value;
  CHECK(terms.iou_mask == doctest::Approx(iou));
  CHECK(terms.l1_mask == doctest::Approx(l1));
  CHECK(terms.l1_texture == doctest::Approx(texture));
  CHECK(terms.total == doctest::Approx(3 * l1 + 2 * iou + 0.5 * texture +
                                       options.losses.latent.weight * terms.latent));
  // Screening computes the silhouette terms too, with the same values (the silhouette does not
  // depend on the texture).
  const LossTerms shape = fixture.objective->evaluate_shapes(z, {1}, fixture.camera)[0];
  CHECK(shape.iou_mask == terms.iou_mask);
  CHECK(shape.l1_mask == terms.l1_mask);
  CHECK(shape.l1_texture == 0);
  CHECK(shape.total == doctest::Approx(terms.total - 0.5 * texture));
}

TEST_CASE("both objectives refuse a prepared photo of another size than they render") {
  auto generator = test::small_inversion_generator(3);
  const Mesh sphere = make_template_sphere(16);
  InversionOptions options;
  options.image_size = 64;
  const SyntheticPhoto photo =
      render_generator_sample(*generator, prior::sample_latent(1, 8, 5, std::nullopt), {1},
                              render::turntable_views(12)[0].camera, 48);
  const PreparedPhoto wrong = prepare_photo(photo.photo, photo.mask, 48);
  InversionObjective with_prior(*generator, sphere, options);
  DirectObjective without_prior(sphere, 32, options);
  CHECK_THROWS_WITH_AS(with_prior.set_target(wrong),
                       "the prepared photo is 48x48, the objective renders at 64", Error);
  CHECK_THROWS_WITH_AS(without_prior.set_target(wrong),
                       "the prepared photo is 48x48, the objective renders at 64", Error);
  with_prior.set_target(prepare_photo(photo.photo, photo.mask, 64));
  CHECK(with_prior
            .evaluate(prior::sample_latent(1, 8, 6, std::nullopt), {1},
                      render::turntable_views(12)[0].camera, false)
            .finite);
}

namespace {

// The generator's mesh head zeroed: every z decodes to the template sphere, so the render's mask
// does not move with z and the texture terms are differentiable functions of z up to the
// Chamfer argmin switches and VGG's ReLU kinks (both continuous).
void fixed_shape(prior::Generator& generator) {
  for (const nn::StateEntry& entry : generator.state()) {
    if (entry.name.find("conv_mesh.") != std::string::npos) entry.tensor->set_zero();
  }
}

// Directional checks of `fixture`'s objective at `trials` random z (and camera, with
// `move_camera`): how many agree within `tolerance`; all must agree in sign.
int agreeing_directions(ObjectiveFixture& fixture, uint64_t first_z, int trials, double tolerance,
                        bool move_camera) {
  std::mt19937 rng{uint32_t(first_z)};
  int agreeing = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const nn::Tensor z = prior::sample_latent(1, 8, first_z + uint64_t(trial), std::nullopt);
    const DirectionalCheck check =
        check_direction(*fixture.objective, z, fixture.camera, rng, 1e-3f, move_camera);
    MESSAGE("analytic " << check.analytic << ", numeric " << check.numeric);
    CHECK((check.numeric > 0) == (check.analytic > 0));
    if (std::abs(check.numeric - check.analytic) <= tolerance * std::abs(check.analytic)) {
      ++agreeing;
    }
  }
  return agreeing;
}

}  // namespace

TEST_CASE(
    "objective gradient of the texture terms alone (reverse pixel direction; VGG feature term) "
    "matches central differences through generator, renderer, VGG and the Chamfer term") {
  test::ScratchFolder folder;
  test::write_random_vgg(folder.file("vgg.safetensors"), 21);
  struct Variant {
    const char* name;
    bool vgg;
  };
  for (const Variant variant :
       {Variant{"photo → render alone", false}, Variant{"VGG alone", true}}) {
    CAPTURE(std::string(variant.name));
    InversionOptions options = small_options();
    options.losses.chamfer_mask.enabled = false;
    options.losses.latent.enabled = false;
    if (variant.vgg) {
      use_vgg_weights(options, folder.file("vgg.safetensors"));
      options.losses.chamfer_texture_pixel.enabled = false;
    } else {
      options.losses.chamfer_texture_pixel.weight = 0;  // the reverse direction alone
      set_reverse_texture_weight(options, 1.0);
    }
    ObjectiveFixture fixture(17, options);
    fixed_shape(*fixture.generator);
    const LossTerms t =
        fixture.objective
            ->evaluate(prior::sample_latent(1, 8, 90, std::nullopt), {1}, fixture.camera, false)
            .terms;
    const double value = variant.vgg
                             ? loss::kChamferTextureFeatureWeight * t.chamfer_texture_feature
                             : t.chamfer_texture_pixel_reverse;
    CHECK(value > 0);
    CHECK(t.total == doctest::Approx(value));
    // The shape and camera fixed: the derivatives agree closely in every direction.
    CHECK(agreeing_directions(fixture, 90, 4, 0.02, false) == 4);
  }
}

TEST_CASE(
    "objective gradient of the full objective with VGG, and with the pixel term's reverse "
    "direction, agrees with central differences") {
  test::ScratchFolder folder;
  test::write_random_vgg(folder.file("vgg.safetensors"), 22);
  for (const bool reverse : {false, true}) {
    CAPTURE(reverse);
    InversionOptions options = small_options();
    use_vgg_weights(options, folder.file("vgg.safetensors"));
    options.losses.chamfer_texture_pixel_reverse.enabled = reverse;
    ObjectiveFixture fixture(19, options);
    const LossTerms t =
        fixture.objective
            ->evaluate(prior::sample_latent(1, 8, 95, std::nullopt), {1}, fixture.camera, false)
            .terms;
    const loss::LossOptions& w = options.losses;
    CHECK(t.chamfer_texture_feature > 1);
    CHECK((t.chamfer_texture_pixel_reverse > 1) == reverse);  // 0 when off
    CHECK(t.total ==
          doctest::Approx(w.chamfer_mask.weight * t.chamfer_mask +
                          w.chamfer_texture_pixel.weight * t.chamfer_texture_pixel +
                          w.chamfer_texture_pixel_reverse.weight * t.chamfer_texture_pixel_reverse +
                          w.chamfer_texture_feature.weight * t.chamfer_texture_feature +
                          w.latent.weight * t.latent));
    // With the shape and camera moving, pixels entering or leaving the hard mask are not
    // differentiated (method-reference §4); the reverse direction feels them most (the photo's
    // pixels outside the render match its border pixels): the sign always, half within 10 %.
    CHECK(agreeing_directions(fixture, 95, 4, 0.1, true) >= 2);
  }
}

TEST_CASE("objective refuses a missing, truncated or foreign VGG file, naming it") {
  test::ScratchFolder folder;
  auto generator = test::small_inversion_generator(23);
  const Mesh sphere = make_template_sphere(16);
  const auto build = [&](const std::string& path) {
    InversionOptions options = small_options();
    use_vgg_weights(options, path);
    InversionObjective objective(*generator, sphere, options);
  };
  CHECK_THROWS_WITH_AS(build(folder.file("absent.safetensors")),
                       doctest::Contains("absent.safetensors"), Error);
  const std::string good = folder.file("vgg.safetensors");
  test::write_random_vgg(good, 24);
  build(good);
  const std::string truncated = folder.file("truncated.safetensors");
  std::filesystem::copy_file(good, truncated);
  std::filesystem::resize_file(truncated, std::filesystem::file_size(good) / 2);
  CHECK_THROWS_WITH_AS(build(truncated), doctest::Contains("truncated.safetensors"), Error);
  const std::string foreign = folder.file("generator.safetensors");
  nn::write_state(foreign, {{"architecture", "convmesh_generator"}}, generator->state());
  CHECK_THROWS_WITH_AS(build(foreign), doctest::Contains("generator.safetensors: not a VGG-19"),
                       Error);
}
