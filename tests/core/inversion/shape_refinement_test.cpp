// The shape refinement past the prior: its objective's gradient w.r.t. the residual and the camera
// (central differences, on the real sample photo), that it raises the mask IoU of a real photo
// with the bundled prior and leaves the latent stages as they were, and its option checks.
#include "core/inversion/shape_refinement.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <limits>
#include <random>

#include "core/reconstruction/default_model.h"
#include "core/reconstruction/reconstruction_method.h"
#include "geometry/camera_json.h"
#include "geometry/error.h"
#include "geometry/image_io.h"
#include "geometry/template_sphere.h"

using namespace meshinv;
using namespace meshinv::inversion;
namespace fs = std::filesystem;

namespace {

constexpr int kSize = 64;     // photo side: under 8192 points, so no Chamfer subsampling
constexpr int kTexture = 16;  // full texture side of the gradient test
constexpr int kRings = 16;
constexpr int kMapSize = 32;

std::string sample(const std::string& name) {
  return (fs::path(MESHINV_TEST_DATA_DIR) / ".." / ".." / "samples" / "photos" / name).string();
}

PlanarMap random_map(int height, int width, float sigma, std::mt19937& rng) {
  std::normal_distribution<float> normal(0.0f, sigma);
  PlanarMap map(3, height, width);
  for (float& v : map.values) v = normal(rng);
  return map;
}

// The README's car photo, pre-processed at `size`.
PreparedPhoto sample_car(int size) {
  return prepare_photo(read_image(sample("torcs-car4-trb1_0006.png")),
                       read_image(sample("torcs-car4-trb1_0006_mask.png")), size);
}

// Tiny latent stages, so that the refinement has something left to fit.
InversionOptions tiny_inversion(int refine_iterations) {
  InversionOptions options;
  options.image_size = 128;
  options.init_samples = 4;
  options.init_finalists = 0;
  options.iterations = {10};
  options.camera_search.refine_iterations = 10;
  options.refinement.iterations = refine_iterations;
  return options;
}

}  // namespace

TEST_CASE(
    "the refinement objective's gradient w.r.t. the residual and camera matches central "
    "differences") {
  const PreparedPhoto photo = sample_car(kSize);
  const WeakPerspectiveCamera<float> camera =
      camera_in_crop(read_camera_json(sample("torcs-car4-trb1_0006_camera.json")), photo);
  InversionOptions options;
  options.image_size = kSize;
  options.losses.chamfer_texture_pixel.enabled = false;  // the hard mask has no gradient (§4)
  options.refinement.smoothness_weight = 1e-2;           // large enough to matter in the check
  options.refinement.residual_weight = 0.5;
  // The soft silhouette's gradient stops at each face's grown bounding box (docs/reconstruction.md,
  // objective options): its own check is the inversion objective's.
  options.refinement.silhouette_weight = 0;
  RefinementObjective objective(make_template_sphere(kRings), kMapSize, kTexture, options);
  objective.set_target(photo);
  std::mt19937 rng(7);
  PlanarMap texture = random_map(kTexture, kTexture, 0.5f, rng);
  texture.values = texture.values.array().tanh().matrix();
  for (int trial = 0; trial < 3; ++trial) {
    const PlanarMap base = random_map(kMapSize, kMapSize / 2, 0.05f, rng);
    const PlanarMap residual = random_map(kMapSize, kMapSize / 2, 0.03f, rng);
    const PlanarMap direction = random_map(kMapSize, kMapSize / 2, 1.0f, rng);
    Eigen::Matrix<float, 7, 1> camera_direction;
    for (float& v : camera_direction) v = std::normal_distribution<float>(0.0f, 0.1f)(rng);
    const DirectObjectiveValue value = objective.evaluate(base, residual, texture, camera, true);
    REQUIRE(value.finite);
    CHECK(value.terms.residual ==
          doctest::Approx(residual.values.squaredNorm() / double(residual.values.size())));
    CHECK(value.terms.smoothness > 0);
    const double analytic =
        value.shape_gradient.values.cast<double>().dot(direction.values.cast<double>()) +
        value.camera_gradient.cast<double>().dot(camera_direction.cast<double>());
    const auto at = [&](float t) {
      PlanarMap moved = residual;
      moved.values += t * direction.values;
      const auto c =
          WeakPerspectiveCamera<float>::from_vector(camera.to_vector() + t * camera_direction);
      return objective.evaluate(base, moved, texture, c, false).terms.total;
    };
    const float step = 1e-4f;
    const double numeric = (at(step) - at(-step)) / (2.0 * step);
    CAPTURE(trial);
    MESSAGE("analytic " << analytic << ", numeric " << numeric);
    CHECK(numeric == doctest::Approx(analytic).epsilon(0.02));
  }
}

TEST_CASE("the refinement raises the mask IoU of a real car photo and keeps the latent stages") {
  const PreparedPhoto photo = sample_car(128);
  reconstruction::ReconstructionMethod plain(reconstruction::default_model_path(),
                                             tiny_inversion(0));
  reconstruction::ReconstructionMethod refining(reconstruction::default_model_path(),
                                                tiny_inversion(40));
  const InversionResult before = plain.run(photo, std::nullopt, std::nullopt);
  std::vector<std::string> phases;
  const InversionResult after =
      refining.run(photo, std::nullopt, std::nullopt, [&](const Progress& p) {
        if (phases.empty() || phases.back() != p.phase) phases.push_back(p.phase);
      });
  CHECK_FALSE(before.refinement.has_value());
  REQUIRE(after.refinement.has_value());
  CHECK(phases.back() == "refine");
  // The latent stages ran as without refinement; the refinement is one more stage.
  CHECK(after.z.flat() == before.z.flat());
  CHECK(after.refinement->mask_iou_before == before.mask_iou);
  CHECK(after.refinement->vertices_before ==
        (before.unfolded_mirror_pairs > 0 ? before.unfolded_vertices_before : before.vertices));
  REQUIRE(after.stages.size() == 2);
  CHECK(after.stages.back().losses.size() == 40);
  CHECK(after.texture.values == before.texture.values);  // the texture of z, fixed
  MESSAGE("mask IoU " << before.mask_iou << " -> " << after.mask_iou);
  CHECK(after.mask_iou > before.mask_iou + 0.005);
  CHECK(after.final_losses.residual > 0);
  // Still mirror-symmetric: each negative vertex is the mirror image of its positive one.
  const MirrorSymmetry symmetry =
      find_mirror_symmetry(extract_mesh_arrays(refining.template_mesh()).vertices);
  for (size_t i = 0; i < symmetry.negative.size(); ++i) {
    const Eigen::RowVector3f p = after.vertices.row(symmetry.positive[i]);
    const Eigen::RowVector3f n = after.vertices.row(symmetry.negative[i]);
    CHECK((n - Eigen::RowVector3f(-p.x(), p.y(), p.z())).norm() < 1e-5f);
  }
}

TEST_CASE("the refinement's sharp soft silhouette fits the outline closer than the reference's") {
  // At the reference's σ (scaled to the same width in pixels) the soft IoU is best with the hard
  // edge inside the mask (inversion_options.h, kRefineSilhouetteSharpness).
  const PreparedPhoto photo = sample_car(128);
  InversionOptions reference_edge = tiny_inversion(40);
  reference_edge.refinement.silhouette_sharpness = render::kSoftSharpness;
  reconstruction::ReconstructionMethod sharp(reconstruction::default_model_path(),
                                             tiny_inversion(40));
  reconstruction::ReconstructionMethod soft(reconstruction::default_model_path(), reference_edge);
  const InversionResult a = sharp.run(photo, std::nullopt, std::nullopt);
  const InversionResult b = soft.run(photo, std::nullopt, std::nullopt);
  MESSAGE("mask IoU " << b.refinement->mask_iou_before << " -> " << b.mask_iou << " (σ "
                      << render::kSoftSharpness << "), " << a.mask_iou << " (σ "
                      << kRefineSilhouetteSharpness << ")");
  CHECK(a.refinement->mask_iou_before == b.refinement->mask_iou_before);
  CHECK(a.mask_iou > b.mask_iou + 0.005);
}

TEST_CASE("refinement options are checked") {
  InversionOptions options;
  CHECK_NOTHROW(validate(options));
  const auto refuses = [](auto change) {
    InversionOptions bad;
    change(bad.refinement);
    CHECK_THROWS_AS(validate(bad), Error);
  };
  refuses([](RefinementOptions& r) { r.iterations = -1; });
  refuses([](RefinementOptions& r) { r.iterations = kMaxStageIterations + 1; });
  refuses([](RefinementOptions& r) { r.smoothness_weight = -1; });
  refuses([](RefinementOptions& r) { r.residual_weight = std::nan(""); });
  refuses([](RefinementOptions& r) { r.learning_rate = 0; });
  refuses([](RefinementOptions& r) { r.pose_learning_rate = -1e-3f; });
  refuses([](RefinementOptions& r) { r.silhouette_sharpness = 0; });
  refuses([](RefinementOptions& r) {
    r.silhouette_sharpness = std::numeric_limits<float>::infinity();
  });
  options.refinement.iterations = 0;
  CHECK_NOTHROW(validate(options));
  try {
    InversionOptions bad;
    bad.refinement.iterations = -3;
    validate(bad);
  } catch (const Error& error) {
    CHECK(std::string(error.what()).find("refinement iterations") != std::string::npos);
  }
}
