#include "geometry/camera.h"

#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <random>

#include "geometry/mesh_map_decoder.h"
#include "geometry/npy.h"
#include "geometry/template_sphere.h"
#include "tests/test_support.h"

using namespace meshinv;

namespace {

using CameraD = WeakPerspectiveCamera<double>;
using VerticesD = VerticesT<double>;

// The template and the template deformed by the official generator's first mesh map.
std::vector<VerticesD> test_meshes() {
  const MeshMapDecoder decoder(make_template_sphere(16), 32, 32);
  const NpyArray<float> maps = read_npy_float32(test::data_path("oracle/expected_mesh_map.npy"));
  PlanarMap map(3, 32, 32);
  std::copy_n(maps.values.begin(), 3 * 32 * 32, map.values.data());
  return {decoder.template_vertices().cast<double>(), decoder.vertices(map).cast<double>()};
}

CameraD test_camera(bool unit_quaternion) {
  CameraD camera;
  camera.scale = 0.71;
  camera.tx = 0.13;
  camera.ty = -0.27;
  camera.quaternion = Eigen::Vector4d(0.8, -0.3, 0.45, 0.2);
  if (unit_quaternion) camera.quaternion.normalize();
  return camera;
}

// L = ⟨project(camera, V), G⟩ and its gradient, checked by central differences.
void check_projection_gradient(const CameraD& camera, const VerticesD& vertices,
                               QuaternionMode mode) {
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  VerticesD upstream(vertices.rows(), 3);
  for (double& x : upstream.reshaped()) x = normal(rng);
  auto loss = [&](const CameraD& c, const VerticesD& v) {
    return (project(c, v, mode).array() * upstream.array()).sum();
  };
  const ProjectionGradient<double> grad = project_backward(camera, vertices, upstream, mode);
  const double h = 1e-6;
  for (int p = 0; p < 7; ++p) {
    Eigen::Matrix<double, 7, 1> plus = camera.to_vector(), minus = plus;
    plus[p] += h;
    minus[p] -= h;
    const double numeric =
        (loss(CameraD::from_vector(plus), vertices) - loss(CameraD::from_vector(minus), vertices)) /
        (2 * h);
    CHECK(grad.camera[p] == doctest::Approx(numeric).epsilon(1e-6));
  }
  for (const Eigen::Index i : {Eigen::Index(0), vertices.rows() / 3, vertices.rows() - 1}) {
    for (int k = 0; k < 3; ++k) {
      VerticesD plus = vertices, minus = vertices;
      plus(i, k) += h;
      minus(i, k) -= h;
      const double numeric = (loss(camera, plus) - loss(camera, minus)) / (2 * h);
      CHECK(grad.vertices(i, k) == doctest::Approx(numeric).epsilon(1e-6));
    }
  }
}

}  // namespace

TEST_CASE("qrot with a unit quaternion is the Hamilton rotation") {
  const Eigen::Vector4d q = Eigen::Vector4d(0.6124, 0.3536, -0.6124, 0.3536).normalized();
  const Eigen::Quaterniond eigen_q(q[0], q[1], q[2], q[3]);
  const Eigen::Vector3d v(0.3, -1.1, 0.7);
  CHECK((qrot<double>(q, v) - eigen_q * v).norm() < 1e-12);
}

TEST_CASE("camera projection applies scale, rotation, translation and the NDC flip") {
  CameraD camera;
  camera.scale = 2.0;
  camera.tx = 0.1;
  camera.ty = 0.2;
  VerticesD v(1, 3);
  v << 0.5, 0.25, 1.0;
  const VerticesD ndc = project(camera, v);  // identity rotation
  CHECK(ndc(0, 0) == doctest::Approx(1.1));
  CHECK(ndc(0, 1) == doctest::Approx(-0.7));
  CHECK(ndc(0, 2) == doctest::Approx(-2.0));
}

TEST_CASE("raw quaternions are used as stored, as the reference does") {
  CameraD camera;
  camera.quaternion = Eigen::Vector4d(2.0, 0.0, 0.0, 0.0);  // |q| = 2, no rotation axis
  VerticesD v(1, 3);
  v << 0.0, 1.0, 0.0;
  // qrot with q = (2, 0, 0, 0) is the identity; with q⃗ ≠ 0 and |q| ≠ 1 it scales.
  CHECK(project(camera, v, QuaternionMode::raw)(0, 1) == doctest::Approx(-1.0));
  camera.quaternion = Eigen::Vector4d(0.0, 2.0, 0.0, 0.0);
  CHECK(project(camera, v, QuaternionMode::raw)(0, 1) == doctest::Approx(7.0));
  CHECK(project(camera, v, QuaternionMode::normalized)(0, 1) == doctest::Approx(1.0));
}

TEST_CASE("camera projection gradients pass finite-difference checks") {
  for (const VerticesD& vertices : test_meshes()) {
    check_projection_gradient(test_camera(true), vertices, QuaternionMode::raw);
    check_projection_gradient(test_camera(false), vertices, QuaternionMode::raw);
    check_projection_gradient(test_camera(false), vertices, QuaternionMode::normalized);
  }
}

TEST_CASE("pixel centres follow the rasterizer convention") {
  const Eigen::Vector2f top_left = pixel_center_ndc(0, 0, 256, 256);
  CHECK(top_left.x() == doctest::Approx(-255.0 / 256));
  CHECK(top_left.y() == doctest::Approx(255.0 / 256));
  const Eigen::Vector2f bottom_right = pixel_center_ndc(255, 255, 256, 256);
  CHECK(bottom_right.x() == doctest::Approx(255.0 / 256));
  CHECK(bottom_right.y() == doctest::Approx(-255.0 / 256));
  const Eigen::Vector2f wide = pixel_center_ndc(17, 100, 256, 128);  // non-square: per-axis size
  CHECK(wide.x() == doctest::Approx((2.0 * 17 + 1 - 256) / 256));
  CHECK(wide.y() == doctest::Approx((128.0 - 2 * 100 - 1) / 128));
}
