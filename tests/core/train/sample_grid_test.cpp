#include "core/train/sample_grid.h"

#include <doctest/doctest.h>

#include "geometry/template_sphere.h"
#include "tests/core/train/tiny_training.h"

using namespace meshinv;
using namespace meshinv::train;

namespace {

// Object pixels of column x: the first and last rows that are not white (−1 when none).
std::pair<int, int> column_extent(const Image& picture, int x) {
  int top = -1, bottom = -1;
  for (int y = 0; y < picture.height; ++y) {
    if (picture.at(x, y, 0) < 0.99f) {
      if (top < 0) top = y;
      bottom = y;
    }
  }
  return {top, bottom};
}

int silhouette_width(const Image& picture) {
  int left = picture.width, right = -1;
  for (int x = 0; x < picture.width; ++x) {
    if (column_extent(picture, x).first >= 0) {
      left = std::min(left, x);
      right = std::max(right, x);
    }
  }
  return right - left + 1;
}

}  // namespace

TEST_CASE("sample views show a car-like body upright from the side, the front and the back") {
  // Long along the front axis (+y), narrow, low, with a cabin on top in the middle.
  MeshArrays body = extract_mesh_arrays(make_template_sphere(16));
  for (Eigen::Index v = 0; v < body.vertices.rows(); ++v) {
    auto p = body.vertices.row(v);
    p.x() *= 0.45f;
    p.z() *= (p.z() > 0 && std::abs(p.y()) < 0.4f) ? 0.9f : 0.3f;
  }
  PlanarMap texture(3, 8, 8);
  texture.values.setConstant(-1.0f);
  render::RenderSettings settings;
  settings.width = settings.height = 96;
  const std::vector<Image> views = sample_views(body, texture, settings, 4);
  REQUIRE(views.size() == 4);
  const int side = silhouette_width(views[0]), front = silhouette_width(views[1]);
  CHECK(side > 2 * front);  // azimuth 0 and 180: the side; 90 and 270: the front and the back
  CHECK(std::abs(silhouette_width(views[2]) - side) <= 2);
  CHECK(std::abs(silhouette_width(views[3]) - front) <= 2);
  // The cabin rises above the body's ends, so the picture's top is the object's up.
  for (int k : {0, 2}) {
    const Image& view = views[k];
    const std::pair<int, int> centre = column_extent(view, view.width / 2);
    const std::pair<int, int> end = column_extent(view, view.width / 2 + side / 3);
    REQUIRE(centre.first >= 0);
    REQUIRE(end.first >= 0);
    CHECK(centre.first + 8 < end.first);
    CHECK(std::abs(centre.second - end.second) < 8);
  }
}

TEST_CASE("the sample grid has a texture and the views per code, the same for the same seed") {
  const TrainingConfig config = test::tiny_training_config();
  auto generator = std::make_unique<prior::Generator>(config.generator);
  generator->initialize_weights(5);
  TrainableGenerator trainable(std::move(generator), 6);
  const Mesh sphere = make_template_sphere(16);
  SampleGridOptions options;
  options.samples = 2;
  options.views = 3;
  options.view_size = 48;
  const Image grid = sample_grid(trainable, sphere, options);
  CHECK(grid.width == 4 * 48 + 5 * 4);
  CHECK(grid.height == 2 * 48 + 3 * 4);
  const Image again = sample_grid(trainable, sphere, options);
  CHECK(again.pixels == grid.pixels);
  options.seed = 1;
  CHECK(sample_grid(trainable, sphere, options).pixels != grid.pixels);
}
