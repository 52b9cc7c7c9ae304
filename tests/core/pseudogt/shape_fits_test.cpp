// The per-asset shared fit's last line of defence (finding F2): a view that turns the shared fit
// non-finite although MeshFitter::prepare_view let it through is found, left out, and the asset
// fitted on the rest.
#include "core/pseudogt/shape_fits.h"

#include <doctest/doctest.h>

#include <Eigen/Geometry>

#include "core/render/renderer.h"
#include "geometry/error.h"
#include "geometry/template_sphere.h"

using namespace meshinv;
using namespace meshinv::pseudogt;

namespace {

WeakPerspectiveCamera<float> camera_at(float yaw) {
  WeakPerspectiveCamera<float> camera;
  camera.scale = 0.6f;
  const Eigen::Quaternionf q = Eigen::AngleAxisf(0.3f, Eigen::Vector3f::UnitX()) *
                               Eigen::AngleAxisf(yaw, Eigen::Vector3f::UnitY());
  camera.quaternion = Eigen::Vector4f(q.w(), q.x(), q.y(), q.z());
  return camera;
}

FitView sphere_view(const MeshFitter& fitter, float yaw) {
  render::RenderSettings settings;
  settings.width = settings.height = 48;
  settings.soft_silhouette = false;
  render::Renderer renderer(settings);
  const PlanarMap texture(3, 2, 2);
  const MeshArrays& mesh = fitter.mesh();
  const Image mask =
      renderer.render(project(camera_at(yaw), mesh.vertices), mesh, texture).hard_mask;
  return fitter.prepare_view(mask, camera_at(yaw));
}

}  // namespace

TEST_CASE("shared mesh fit: a view that makes it non-finite is left out, the rest fitted") {
  MeshFitOptions options;
  options.iterations = 3;
  options.fit_size = 32;
  MeshFitter fitter(make_template_sphere(16), options);
  const FitView a = sphere_view(fitter, 0.4f), b = sphere_view(fitter, 2.0f);
  FitView poisoned = sphere_view(fitter, -1.0f);
  poisoned.crop_camera.scale = 1e30f;  // past prepare_view's check

  std::vector<size_t> dropped;
  const MeshFit good = fit_shared_mesh(fitter, {a, b}, dropped);
  CHECK(dropped.empty());
  const MeshFit rescued = fit_shared_mesh(fitter, {a, poisoned, b}, dropped);
  CHECK(dropped == std::vector<size_t>{1});
  CHECK(rescued.vertices.allFinite());
  CHECK(rescued.view_mask_ious.size() == 2);
  CHECK(rescued.mesh_map.values == good.mesh_map.values);  // the fit of the two good views

  dropped.clear();
  CHECK_THROWS_AS(fit_shared_mesh(fitter, {poisoned}, dropped), Error);
  CHECK(dropped.empty());
}
