#include "core/render/turntable.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace meshinv::render {
namespace {

// Hamilton product a ⊗ b of (w, x, y, z) quaternions: b is applied first.
Eigen::Vector4f hamilton(const Eigen::Vector4f& a, const Eigen::Vector4f& b) {
  const Eigen::Vector3f av = a.tail<3>(), bv = b.tail<3>();
  Eigen::Vector4f q;
  q[0] = a[0] * b[0] - av.dot(bv);
  q.tail<3>() = a[0] * bv + b[0] * av + av.cross(bv);
  return q;
}

Eigen::Vector4f axis_angle(const Eigen::Vector3f& axis, double degrees) {
  const double half = degrees * std::acos(-1.0) / 360.0;
  Eigen::Vector4f q;
  q << float(std::cos(half)), (float(std::sin(half)) * axis);
  return q;
}

}  // namespace

Eigen::Vector4f turntable_canonical_quaternion() {
  // scipy from_euler('xyz', [0, −90, 90 − 30]) is extrinsic: x first, then y, then z.
  return hamilton(axis_angle(Eigen::Vector3f::UnitZ(), 60.0),
                  axis_angle(Eigen::Vector3f::UnitY(), -90.0));
}

std::vector<TurntableView> turntable_views(int views) {
  std::vector<TurntableView> result;
  const Eigen::Vector4f q0 = turntable_canonical_quaternion();
  for (int k = 0; k < views; ++k) {
    TurntableView view;
    view.azimuth_degrees = int(std::lround(360.0 * k / views));
    view.camera.scale = kTurntableScale;
    view.camera.quaternion =
        hamilton(axis_angle(Eigen::Vector3f::UnitY(), view.azimuth_degrees), q0);
    result.push_back(view);
  }
  return result;
}

std::vector<WeakPerspectiveCamera<float>> photo_turntable_cameras(
    const WeakPerspectiveCamera<float>& photo, int views) {
  std::vector<WeakPerspectiveCamera<float>> cameras;
  const Eigen::Vector4f q = photo.quaternion.normalized();
  for (int k = 0; k < views; ++k) {
    WeakPerspectiveCamera<float> camera;
    camera.scale = kTurntableScale;
    camera.quaternion = hamilton(axis_angle(Eigen::Vector3f::UnitY(), 360.0 * k / views), q);
    cameras.push_back(camera);
  }
  return cameras;
}

MatrixX3fR centred_vertices(const MatrixX3fR& vertices) {
  MatrixX3fR centred = vertices;
  centred.rowwise() -= vertices.colwise().mean();
  return centred;
}

Image white_background_picture(const RenderResult& render) {
  Image picture(render.image.width, render.image.height, render.image.channels);
  for (size_t p = 0; p < render.hard_mask.pixels.size(); ++p) {
    const float background = 1.0f - render.hard_mask.pixels[p];
    for (int c = 0; c < picture.channels; ++c) {
      const size_t i = p * size_t(picture.channels) + size_t(c);
      picture.pixels[i] = std::clamp(render.image.pixels[i] * 0.5f + 0.5f + background, 0.0f, 1.0f);
    }
  }
  return picture;
}

std::vector<Image> render_centred_views(const MeshArrays& mesh, const PlanarMap& texture,
                                        const RenderSettings& settings,
                                        const std::vector<WeakPerspectiveCamera<float>>& cameras) {
  RenderSettings hard_only = settings;
  hard_only.soft_silhouette = false;
  Renderer renderer(hard_only);
  const MatrixX3fR centred = centred_vertices(mesh.vertices);
  std::vector<Image> pictures;
  for (const WeakPerspectiveCamera<float>& camera : cameras) {
    pictures.push_back(
        white_background_picture(renderer.render(project(camera, centred), mesh, texture)));
  }
  return pictures;
}

std::vector<Image> render_turntable(const MeshArrays& mesh, const PlanarMap& texture,
                                    const RenderSettings& settings, int views) {
  std::vector<WeakPerspectiveCamera<float>> cameras;
  for (const TurntableView& view : turntable_views(views)) cameras.push_back(view.camera);
  return render_centred_views(mesh, texture, settings, cameras);
}

}  // namespace meshinv::render
