#include "core/train/virtual_mirroring.h"

#include <doctest/doctest.h>

#include "core/render/renderer.h"
#include "geometry/mesh_arrays.h"
#include "geometry/template_sphere.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::train;

TEST_CASE("mirror_uv_map is flip then roll by W/2: 0..7 becomes 3,2,1,0,7,6,5,4") {
  PlanarMap row(1, 1, 8);
  for (int x = 0; x < 8; ++x) row.at(0, 0, x) = float(x);
  const PlanarMap m = mirror_uv_map(row);
  const float expected[] = {3, 2, 1, 0, 7, 6, 5, 4};
  for (int x = 0; x < 8; ++x) CHECK(m.at(0, 0, x) == expected[x]);
}

TEST_CASE("the mirrored texture under the mirrored camera renders the flipped photo") {
  const Mesh sphere = make_template_sphere(16);
  const MeshArrays mesh = extract_mesh_arrays(sphere);
  std::mt19937 rng(2);
  const PlanarMap texture = test::random_map(3, 32, 32, rng);
  WeakPerspectiveCamera<float> camera;
  camera.scale = 0.8f;
  camera.tx = 0.1f;
  camera.ty = -0.05f;
  camera.quaternion = Eigen::Vector4f(0.9f, 0.2f, 0.3f, 0.1f).normalized();
  render::RenderSettings settings;
  settings.width = settings.height = 48;
  settings.soft_silhouette = false;
  render::Renderer renderer(settings);
  const auto picture = [&](const PlanarMap& t, const WeakPerspectiveCamera<float>& c) {
    const render::RenderResult& r = renderer.render(project(c, mesh.vertices), mesh, t);
    PlanarMap image(3, 48, 48);
    for (int y = 0; y < 48; ++y) {
      for (int x = 0; x < 48; ++x) {
        for (int ch = 0; ch < 3; ++ch) image.at(ch, y, x) = r.image.at(x, y, ch);
      }
    }
    return image;
  };
  const PlanarMap flipped = flip_image_horizontally(picture(texture, camera));
  const PlanarMap mirrored = picture(mirror_uv_map(texture), mirror_camera(camera));
  // Same coverage; colours equal up to the texel-centre sampling of the reflected UVs.
  int differing = 0;
  for (Eigen::Index i = 0; i < flipped.values.size(); ++i) {
    if (std::abs(flipped.values[i] - mirrored.values[i]) > 0.35f) ++differing;
  }
  CHECK(differing < flipped.values.size() / 50);
  CHECK((flipped.values - mirrored.values).cwiseAbs().mean() < 0.05f);
}
