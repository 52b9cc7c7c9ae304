#include "core/render/turntable.h"

#include <doctest/doctest.h>

#include <Eigen/Geometry>

#include "geometry/contact_sheet.h"
#include "geometry/template_sphere.h"
#include "geometry/texture_image.h"

using namespace meshinv;
using namespace meshinv::render;

TEST_CASE("turntable canonical rotation is the reference's R0 = Rz(60)·Ry(-90)") {
  const Eigen::Vector4f q = turntable_canonical_quaternion();
  CHECK((q - Eigen::Vector4f(0.6124f, 0.3536f, -0.6124f, 0.3536f)).cwiseAbs().maxCoeff() < 1e-4f);
  const Eigen::Matrix3f r = Eigen::Quaternionf(q[0], q[1], q[2], q[3]).toRotationMatrix();
  Eigen::Matrix3f expected;
  expected << 0, -0.8660254f, -0.5f, 0, 0.5f, -0.8660254f, 1, 0, 0;
  CHECK((r - expected).cwiseAbs().maxCoeff() < 1e-6f);
}

TEST_CASE("turntable views step the azimuth about y, applied after R0") {
  const std::vector<TurntableView> views = turntable_views(12);
  REQUIRE(views.size() == 12);
  CHECK(views[1].azimuth_degrees == 30);
  CHECK(views[11].azimuth_degrees == 330);
  const Eigen::Vector4f q0 = turntable_canonical_quaternion();
  const Eigen::Quaternionf r0(q0[0], q0[1], q0[2], q0[3]);
  const Eigen::Vector4f q = views[3].camera.quaternion;  // 90°
  const Eigen::Quaternionf r(q[0], q[1], q[2], q[3]);
  const Eigen::Vector3f v(0.3f, -0.2f, 0.9f);
  const Eigen::Vector3f expected =
      Eigen::AngleAxisf(float(M_PI / 2), Eigen::Vector3f::UnitY()) * (r0 * v);
  CHECK((r * v - expected).norm() < 1e-5f);
  CHECK(views[3].camera.scale == kTurntableScale);
}

TEST_CASE("turntable pictures are on white and the sphere fills the same area in every view") {
  const MeshArrays sphere = extract_mesh_arrays(make_template_sphere(16));
  PlanarMap texture(3, 8, 8);  // colour −1: black, so the object is dark on white
  texture.values.setConstant(-1.0f);
  RenderSettings settings;
  settings.width = settings.height = 64;
  const std::vector<Image> pictures = render_turntable(sphere, texture, settings);
  REQUIRE(pictures.size() == 12);
  for (const Image& picture : pictures) {
    CHECK(picture.at(0, 0, 0) == 1.0f);    // background
    CHECK(picture.at(32, 32, 0) < 1e-6f);  // object centre: black, up to rounding
  }
  const Image sheet = contact_sheet(pictures, 4);
  CHECK(sheet.width == 4 * 64 + 5 * 4);
  CHECK(sheet.height == 3 * 64 + 4 * 4);
}

TEST_CASE("textures convert between images and [-1, 1] maps") {
  Image image(4, 2, 3);
  for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = float(i % 5) / 4.0f;
  const PlanarMap texture = texture_from_image(image);
  CHECK(texture.at(1, 0, 2) == doctest::Approx(2 * image.at(2, 0, 1) - 1));
  CHECK(image_from_texture(texture).pixels == image.pixels);
}

TEST_CASE("the photo turntable starts at the photo's rotation and spins about the picture's vertical") {
  WeakPerspectiveCamera<float> photo;
  photo.scale = 1.3f;
  photo.tx = 0.2f;
  photo.quaternion = Eigen::Vector4f(0.9f, 0.3f, -0.2f, 0.1f) * 2.0f;  // not unit: normalised
  const std::vector<WeakPerspectiveCamera<float>> cameras = photo_turntable_cameras(photo, 12);
  REQUIRE(cameras.size() == 12);
  const Eigen::Vector4f q = photo.quaternion.normalized();
  const Eigen::Quaternionf r_photo(q[0], q[1], q[2], q[3]);
  const Eigen::Vector3f v(0.3f, -0.2f, 0.9f);
  for (int k : {0, 3, 7}) {
    const Eigen::Vector4f qk = cameras[size_t(k)].quaternion;
    const Eigen::Quaternionf r(qk[0], qk[1], qk[2], qk[3]);
    const Eigen::Vector3f expected =
        Eigen::AngleAxisf(float(M_PI) * float(k) / 6.0f, Eigen::Vector3f::UnitY()) * (r_photo * v);
    CHECK((r * v - expected).norm() < 1e-5f);
    CHECK(cameras[size_t(k)].scale == kTurntableScale);
    CHECK(cameras[size_t(k)].tx == 0.0f);
  }
  // A point on the picture's vertical through the centre stays there in every view.
  const Eigen::Vector3f up_in_object = r_photo.inverse() * Eigen::Vector3f(0, 1, 0);
  for (const WeakPerspectiveCamera<float>& camera : cameras) {
    const Eigen::Vector3f seen = qrot(camera.quaternion, up_in_object);
    CHECK(std::abs(seen.x()) < 1e-5f);
    CHECK(std::abs(seen.z()) < 1e-5f);
  }
}
