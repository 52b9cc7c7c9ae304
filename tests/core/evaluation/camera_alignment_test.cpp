#include "core/evaluation/camera_alignment.h"

#include <doctest/doctest.h>

#include <random>

#include "geometry/template_sphere.h"

using namespace meshinv;
using namespace meshinv::evaluation;

namespace {

WeakPerspectiveCamera<float> random_camera(std::mt19937& rng, bool unit) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  WeakPerspectiveCamera<float> c;
  c.scale = 0.5f + 0.3f * u(rng);
  c.tx = 0.2f * u(rng), c.ty = 0.2f * u(rng);
  c.quaternion = Eigen::Vector4f(u(rng), u(rng), u(rng), u(rng));
  if (unit) c.quaternion.normalize();
  return c;
}

}  // namespace

TEST_CASE(
    "camera alignment: the truth's camera shows the aligned mesh as the inversion's shows it") {
  std::mt19937 rng(4);
  const MatrixX3fR vertices = extract_mesh_arrays(make_template_sphere(16)).vertices;
  for (const QuaternionMode mode : {QuaternionMode::normalized, QuaternionMode::raw}) {
    const WeakPerspectiveCamera<float> reconstruction = random_camera(rng, false);
    const WeakPerspectiveCamera<float> truth = random_camera(rng, true);
    const MatrixX3fR aligned = align_by_cameras(vertices, reconstruction, mode, truth);
    const MatrixX3fR seen = project(reconstruction, vertices, mode);
    CHECK((project(truth, aligned) - seen).cwiseAbs().maxCoeff() < 1e-5f);
  }
  // The same camera: the identity.
  const WeakPerspectiveCamera<float> c = random_camera(rng, true);
  CHECK((align_by_cameras(vertices, c, QuaternionMode::normalized, c) - vertices)
            .cwiseAbs()
            .maxCoeff() < 1e-5f);
}

TEST_CASE("camera_in_photo undoes camera_in_crop") {
  Image photo(96, 96, 3), mask(96, 96, 1);
  for (int y = 30; y < 60; ++y) {
    for (int x = 20; x < 70; ++x) mask.at(x, y, 0) = 1.0f;
  }
  const inversion::PreparedPhoto prepared = inversion::prepare_photo(photo, mask, 64);
  std::mt19937 rng(2);
  const WeakPerspectiveCamera<float> camera = random_camera(rng, true);
  const WeakPerspectiveCamera<float> back =
      camera_in_photo(inversion::camera_in_crop(camera, prepared), prepared);
  CHECK((back.to_vector() - camera.to_vector()).cwiseAbs().maxCoeff() < 1e-5f);
}
