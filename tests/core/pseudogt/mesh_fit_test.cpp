#include "core/pseudogt/mesh_fit.h"

#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/inversion/inverter.h"
#include "core/render/renderer.h"
#include "geometry/error.h"
#include "geometry/template_sphere.h"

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
