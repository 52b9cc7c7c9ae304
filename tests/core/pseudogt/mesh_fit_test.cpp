#include "core/pseudogt/mesh_fit.h"

#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/inversion/inverter.h"
#include "core/render/renderer.h"
#include "geometry/error.h"
#include "geometry/metrics/surface_chamfer.h"
#include "geometry/template_sphere.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::pseudogt;

namespace {

// A car-like deformation of the template as a half mesh map: stretched along x (the normal
// coefficient grows towards u = 0.5, the +x pole of the half map), flattened in y.
PlanarMap elongating_half_map() {
  PlanarMap half(3, kMeshMapSize, kMeshMapSize / 2);
  const double pi = std::acos(-1.0);
  for (int row = 0; row < kMeshMapSize; ++row) {
    const double v = 1.0 - double(row) / (kMeshMapSize - 1);
    for (int col = 0; col < kMeshMapSize / 2; ++col) {
      const double u = 0.25 + (col + 0.5) / kMeshMapSize;  // half column j ↔ u ∈ [0.25, 0.75]
      const double along_x = std::cos(2 * pi * (u - 0.5));
      half.at(0, row, col) = float(0.7 * std::pow(std::sin(pi * v), 2) * along_x * along_x -
                                   0.25 * std::pow(std::cos(pi * v), 2));
    }
  }
  return half;
}

// A camera at `azimuth` about the object's z axis (up) and `elevation` above the xy plane,
// looking at the origin (the dataset's cameras, docs/datasets.md).
WeakPerspectiveCamera<float> orbit_camera(float azimuth, float elevation) {
  WeakPerspectiveCamera<float> camera;
  camera.scale = 0.6f;
  const Eigen::Quaternionf q = Eigen::AngleAxisf(elevation - 1.5708f, Eigen::Vector3f::UnitX()) *
                               Eigen::AngleAxisf(azimuth, Eigen::Vector3f::UnitZ());
  camera.quaternion = Eigen::Vector4f(q.w(), q.x(), q.y(), q.z());
  return camera;
}

WeakPerspectiveCamera<float> oblique_camera() {
  WeakPerspectiveCamera<float> camera;
  camera.scale = 0.55f;
  camera.tx = 0.05f;
  camera.ty = 0.02f;
  const Eigen::Quaternionf q = Eigen::AngleAxisf(0.3f, Eigen::Vector3f::UnitX()) *
                               Eigen::AngleAxisf(0.6f, Eigen::Vector3f::UnitY());
  camera.quaternion = Eigen::Vector4f(q.w(), q.x(), q.y(), q.z());
  return camera;
}

Image render_mask(const MeshArrays& mesh, const MatrixX3fR& vertices,
                  const WeakPerspectiveCamera<float>& camera, int size) {
  render::RenderSettings settings;
  settings.width = settings.height = size;
  settings.soft_silhouette = false;
  render::Renderer renderer(settings);
  const PlanarMap texture(3, 2, 2);
  return renderer.render(project(camera, vertices), mesh, texture).hard_mask;
}

}  // namespace

TEST_CASE("mesh fit: the mask of a known deformed template is fitted to IoU 0.9") {
  const Mesh sphere = make_template_sphere(16);
  MeshFitOptions options;
  options.threads = 1;
  MeshFitter fitter(sphere, options);
  const MatrixX3fR truth = fitter.vertices_of_half_map(elongating_half_map());
  const WeakPerspectiveCamera<float> camera = oblique_camera();
  const Image mask = render_mask(fitter.mesh(), truth, camera, 192);

  const double sphere_iou =
      inversion::mask_iou(mask, render_mask(fitter.mesh(), fitter.mesh().vertices, camera, 192));
  const MeshFit fit = fitter.fit(mask, camera);
  MESSAGE("IoU: undeformed template ", sphere_iou, ", fitted ", fit.mask_iou, "; loss ",
          fit.losses.front(), " -> ", fit.losses.back());
  CHECK(fit.mask_iou >= 0.9);
  CHECK(fit.mask_iou > sphere_iou + 0.1);
  CHECK(fit.losses.back() < 0.5 * fit.losses.front());
  CHECK(fit.mesh_map.channels == 3);
  CHECK(fit.mesh_map.height == kMeshMapSize);
  CHECK(fit.mesh_map.width == kMeshMapSize);
  // Mirror-symmetric: negative[i] is the mirror image of positive[i], zero vertices stay at x = 0.
  const MirrorSymmetry sym = MeshMapDecoder(sphere, kMeshMapSize, kMeshMapSize).symmetry();
  float asymmetry = 0;
  for (size_t i = 0; i < sym.negative.size(); ++i) {
    const Eigen::RowVector3f n = fit.vertices.row(sym.negative[i]);
    const Eigen::RowVector3f p = fit.vertices.row(sym.positive[i]);
    asymmetry = std::max(asymmetry, (n - Eigen::RowVector3f(-p.x(), p.y(), p.z())).norm());
  }
  for (const int z : sym.zero) asymmetry = std::max(asymmetry, std::abs(fit.vertices(z, 0)));
  CHECK(asymmetry < 1e-5f);
}

TEST_CASE("mesh fit rejects an empty mask and an off-screen camera") {
  const Mesh sphere = make_template_sphere(16);
  MeshFitOptions options;
  options.iterations = 2;
  MeshFitter fitter(sphere, options);
  Image empty(64, 64, 1);
  CHECK_THROWS_AS(fitter.fit(empty, oblique_camera()), Error);
  Image mask(64, 64, 1);
  for (int y = 20; y < 40; ++y)
    for (int x = 20; x < 40; ++x) mask.at(x, y, 0) = 1;
  WeakPerspectiveCamera<float> away = oblique_camera();
  away.tx = 5;
  CHECK_THROWS_AS(fitter.fit(mask, away), Error);
}

TEST_CASE("mesh fit refuses views saying whether the mask or the camera is at fault") {
  const Mesh sphere = make_template_sphere(16);
  MeshFitOptions options;
  options.iterations = 2;
  options.fit_size = 32;
  MeshFitter fitter(sphere, options);
  const Image mask = render_mask(fitter.mesh(), fitter.vertices_of_half_map(elongating_half_map()),
                                 oblique_camera(), 64);
  const auto cause_of = [&](const Image& m, const WeakPerspectiveCamera<float>& camera) {
    try {
      fitter.prepare_view(m, camera);
    } catch (const RefusedView& refused) {
      return std::make_pair(refused.cause, std::string(refused.what()));
    }
    FAIL("the view was accepted");
    return std::make_pair(RefusedView::Cause::mask, std::string());
  };
  Image full(64, 64, 1);
  std::fill(full.pixels.begin(), full.pixels.end(), 1.0f);
  CHECK(cause_of(full, oblique_camera()).first == RefusedView::Cause::mask);
  // Finding F2: scale 1e30 keeps the NDC finite but overflows the fit's gradient.
  WeakPerspectiveCamera<float> absurd = oblique_camera();
  absurd.scale = 1e30f;
  const auto [cause, message] = cause_of(mask, absurd);
  CHECK(cause == RefusedView::Cause::camera);
  CHECK(message.find("not finite") != std::string::npos);
  // The good view still fits, and finitely.
  const MeshFit fit = fitter.fit(mask, oblique_camera());
  CHECK(fit.vertices.allFinite());
}

TEST_CASE(
    "mesh fit: one mesh fitted to several views recovers the shape better than any one view") {
  // The deformed template rendered from six cameras round it, masks written to and read back from
  // PNG files; the truth's surface against each fit by Chamfer-L2 (the shape in 3D, where a single
  // silhouette leaves depth free).
  const Mesh sphere = make_template_sphere(16);
  MeshFitOptions options;
  options.threads = 1;
  options.fit_size = 96;
  options.iterations = 150;
  options.views_per_step = 3;
  MeshFitter fitter(sphere, options);
  const MatrixX3fR truth = fitter.vertices_of_half_map(elongating_half_map());
  const test::ScratchFolder folder;
  std::vector<FitView> views;
  for (int k = 0; k < 6; ++k) {
    const WeakPerspectiveCamera<float> camera = orbit_camera(0.4f + 1.05f * k, 0.1f + 0.12f * k);
    const std::string path = folder.file("mask_" + std::to_string(k) + ".png");
    write_image(path, render_mask(fitter.mesh(), truth, camera, 128));
    views.push_back(fitter.prepare_view(read_image(path), camera));
  }
  auto shape_error = [&](const MatrixX3fR& vertices) {
    return metrics::compare_surfaces(vertices, fitter.mesh().faces, truth, fitter.mesh().faces)
        .chamfer_l2;
  };

  double best_single = 1e30, single_iou_sum = 0;
  for (const FitView& view : views) {
    const MeshFit single = fitter.fit(std::vector<FitView>{view});
    REQUIRE(single.view_mask_ious.size() == 1);
    best_single = std::min(best_single, shape_error(single.vertices));
    single_iou_sum += single.mask_iou;
  }
  const MeshFit joint = fitter.fit(views);
  const double joint_error = shape_error(joint.vertices);
  MESSAGE("Chamfer-L2 to the truth: template ", shape_error(fitter.mesh().vertices),
          ", best single view ", best_single, ", joint ", joint_error, "; mean IoU single ",
          single_iou_sum / 6, ", joint ", joint.mask_iou);
  REQUIRE(joint.view_mask_ious.size() == views.size());
  CHECK(joint_error < 0.5 * best_single);
  for (const double iou : joint.view_mask_ious) CHECK(iou > 0.85);

  // Seeded: the same views give the same mesh; another seed draws other views.
  CHECK(fitter.fit(views).mesh_map.values == joint.mesh_map.values);
  MeshFitOptions reseeded = options;
  reseeded.seed = 2;
  CHECK(MeshFitter(sphere, reseeded).fit(views).mesh_map.values != joint.mesh_map.values);
}

TEST_CASE("mesh fit refuses no view and a view prepared for another fit size") {
  const Mesh sphere = make_template_sphere(16);
  MeshFitOptions options;
  options.iterations = 2;
  MeshFitter fitter(sphere, options);
  CHECK_THROWS_AS(fitter.fit(std::vector<FitView>{}), Error);
  Image mask(64, 64, 1);
  for (int y = 20; y < 40; ++y)
    for (int x = 20; x < 40; ++x) mask.at(x, y, 0) = 1;
  MeshFitOptions smaller = options;
  smaller.fit_size = 32;
  const FitView view = MeshFitter(sphere, smaller).prepare_view(mask, oblique_camera());
  CHECK_THROWS_AS(fitter.fit(std::vector<FitView>{view}), Error);
}
