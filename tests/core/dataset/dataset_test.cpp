// Camera sampling, backgrounds, the manifest format and the dataset picture, on synthetic inputs
// (the real assets are exercised by tests/assets/).
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <fstream>

#include "core/dataset/backgrounds.h"
#include "core/dataset/dataset_manifest.h"
#include "core/dataset/dataset_view.h"
#include "core/dataset/random_view.h"
#include "core/render/turntable.h"
#include "geometry/error.h"
#include "geometry/template_sphere.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::dataset;

namespace {

Eigen::Vector3f ndc_direction(const Eigen::Vector4f& q, const Eigen::Vector3f& v) {
  WeakPerspectiveCamera<float> camera;
  camera.quaternion = q;
  MatrixX3fR points(2, 3);
  points.row(0).setZero();
  points.row(1) = v.transpose();
  const MatrixX3fR ndc = project(camera, points);
  return (ndc.row(1) - ndc.row(0)).transpose();
}

}  // namespace

TEST_CASE("dataset views: up is up, front left at azimuth 0, elevation looks down") {
  const Eigen::Vector3f up(0, 0, 1), front(0, 1, 0);
  const Eigen::Vector4f q0 = view_quaternion(0, 0);
  CHECK((ndc_direction(q0, up) - Eigen::Vector3f(0, 1, 0)).norm() < 1e-5f);
  CHECK((ndc_direction(q0, front) - Eigen::Vector3f(-1, 0, 0)).norm() < 1e-5f);
  // Azimuth 270: the front faces the camera (NDC z towards the viewer).
  CHECK(ndc_direction(view_quaternion(270, 0), front).z() == doctest::Approx(1).epsilon(1e-4));
  // Elevation 30: the top tilts towards the camera by sin 30°, up stays in the picture's y.
  const Eigen::Vector3f up30 = ndc_direction(view_quaternion(75, 30), up);
  CHECK(up30.z() == doctest::Approx(0.5f).epsilon(1e-4));
  CHECK(up30.x() == doctest::Approx(0).scale(1));
  // The turntable's R0 is this pose rolled by 30° in the picture: up keeps a 30° angle.
  const Eigen::Vector3f up_r0 = ndc_direction(render::turntable_canonical_quaternion(), up);
  CHECK(up_r0.z() == doctest::Approx(0).scale(1));
  CHECK(up_r0.y() == doctest::Approx(std::cos(M_PI / 6)).epsilon(1e-4));
}

TEST_CASE("dataset views keep the object inside the picture and are reproducible") {
  const MeshArrays sphere = extract_mesh_arrays(make_template_sphere(16));
  MatrixX3fR car = sphere.vertices;
  car.col(0) *= 0.45f;
  car.col(2) *= 0.35f;
  std::mt19937 rng(7), again(7);
  const ViewSampling sampling;
  for (int i = 0; i < 200; ++i) {
    const View view = sample_view(car, sampling, rng);
    CHECK(view.elevation_degrees >= sampling.elevation_min_degrees);
    CHECK(view.elevation_degrees <= sampling.elevation_max_degrees);
    CHECK(view.azimuth_degrees >= 0);
    CHECK(view.azimuth_degrees < 360);
    const MatrixX3fR ndc = project(view.camera, car);
    CHECK(ndc.leftCols<2>().cwiseAbs().maxCoeff() <= 1 - sampling.margin + 1e-4f);
    const float side =
        (ndc.leftCols<2>().colwise().maxCoeff() - ndc.leftCols<2>().colwise().minCoeff())
            .maxCoeff();
    CHECK(side >= 2 * sampling.fill_min - 1e-4f);
    const View repeat = sample_view(car, sampling, again);
    CHECK(repeat.camera.to_vector() == view.camera.to_vector());
  }
}

TEST_CASE("dataset picture: the photo shows the shaded object where the mask is set") {
  const MeshArrays sphere = two_sided(extract_mesh_arrays(make_template_sphere(16)));
  render::RenderSettings settings;
  settings.width = settings.height = 48;
  settings.shading = true;
  settings.lambert.black = 0.0f;  // the assets' textures are in [0, 1]
  settings.soft_silhouette = false;
  render::Renderer renderer(settings);
  Image flat(2, 2, 3);
  std::fill(flat.pixels.begin(), flat.pixels.end(), 0.8f);
  const PlanarMap texture = unit_texture(flat);
  Image background(48, 48, 3);
  std::fill(background.pixels.begin(), background.pixels.end(), 0.1f);
  WeakPerspectiveCamera<float> camera;
  camera.scale = 0.6f;
  const ViewImages v = render_dataset_view(renderer, sphere, texture, camera, background);
  CHECK(v.covered_pixels > 0.25 * 48 * 48);
  CHECK(v.mask.at(24, 24, 0) == 1.0f);
  CHECK(v.mask.at(0, 0, 0) == 0.0f);
  CHECK(v.photo.at(0, 0, 0) == doctest::Approx(0.1f));
  // Lambert: 0.8 · (ambient + (1 − ambient)·n·l), never brighter than the texture.
  float brightest = 0, darkest = 1;
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 48; ++x) {
      if (v.mask.at(x, y, 0) == 0) continue;
      brightest = std::max(brightest, v.photo.at(x, y, 0));
      darkest = std::min(darkest, v.photo.at(x, y, 0));
    }
  }
  CHECK(brightest <= 0.8f + 1e-5f);
  CHECK(darkest < brightest - 0.1f);
  CHECK(darkest >= 0.8f * settings.lambert.ambient - 1e-5f);
  // One winding culled, the other drawn: as many pixels as the sphere's front half.
  CHECK(sphere.faces.rows() == 2 * 960);
}

TEST_CASE("backgrounds: plain colours, photo crops, and a clear error without photos") {
  test::ScratchFolder scratch;
  Image photo(40, 30, 3);
  for (int y = 0; y < 30; ++y) {
    for (int x = 0; x < 40; ++x) {
      photo.at(x, y, 0) = float(x) / 39.0f;
      photo.at(x, y, 1) = float(y) / 29.0f;
      photo.at(x, y, 2) = 0.5f;
    }
  }
  write_image(scratch.file("a.png"), photo);
  const std::vector<std::string> files = find_background_photos(scratch.file(""));
  REQUIRE(files.size() == 1);
  std::mt19937 rng(3);
  const Backgrounds photos(BackgroundKind::photos, files);
  std::string what;
  const Image crop = photos.draw(16, rng, &what);
  CHECK(what == "photo a.png");
  CHECK(crop.at(3, 8, 2) == doctest::Approx(0.5f).epsilon(0.01));  // 8-bit PNG
  // A crop of a ramp is a ramp (maybe mirrored): rows grow in green.
  CHECK(crop.at(5, 15, 1) > crop.at(5, 0, 1));
  const Backgrounds plain(BackgroundKind::plain, {});
  const Image colour = plain.draw(8, rng, &what);
  CHECK(what == "plain");
  CHECK(colour.at(0, 0, 0) == colour.at(7, 7, 0));
  CHECK_THROWS_WITH_AS(Backgrounds(BackgroundKind::mixed, {}), doctest::Contains("no photos"),
                       Error);
  CHECK_THROWS_WITH_AS(parse_background_kind("noise"), doctest::Contains("plain, photos or mixed"),
                       Error);
}

TEST_CASE("dataset manifest: header, quoting and round trip") {
  test::ScratchFolder scratch;
  std::vector<DatasetRow> rows(2);
  rows[0].id = "a_0000";
  rows[0].split = "train";
  rows[0].asset = "a";
  rows[0].photo = "photos/a_0000.png";
  rows[1].id = "b_0000";
  rows[1].split = "val";
  rows[1].asset = "b";
  rows[1].class_index = 3;
  rows[1].status = "skipped";
  rows[1].reason = "b.obj: assimp cannot read it: \"bad\", line 2";
  const std::string path = scratch.file("manifest.csv");
  write_dataset_manifest(path, rows);
  std::ifstream in(path);
  std::string header;
  std::getline(in, header);
  CHECK(header == "id,split,asset,class,photo,mask,camera,gt_mesh,status,reason");
  const std::vector<DatasetRow> back = read_dataset_manifest(path);
  REQUIRE(back.size() == 2);
  CHECK(back[0].photo == rows[0].photo);
  CHECK(back[1].class_index == 3);
  CHECK(back[1].reason == rows[1].reason);
  std::ofstream(path) << "id,split,asset,class,photo,mask,camera,gt_mesh,status,reason\n"
                      << "a,train,a,x,,,,,ok,\n";
  CHECK_THROWS_WITH_AS(read_dataset_manifest(path), doctest::Contains("not an integer"), Error);
}
