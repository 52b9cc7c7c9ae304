#include "geometry/texture_projection.h"

#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/render/renderer.h"
#include "geometry/bilinear.h"
#include "geometry/error.h"
#include "geometry/mesh_io.h"
#include "geometry/template_sphere.h"
#include "geometry/texture_image.h"
#include "tests/test_support.h"

using namespace meshinv;

namespace {

constexpr int kPhotoSize = 512;
constexpr int kTextureSize = 256;

WeakPerspectiveCamera<float> side_camera() {
  WeakPerspectiveCamera<float> camera;
  camera.scale = 0.8f;
  camera.tx = 0.04f;
  camera.ty = -0.02f;
  // 50° about y, then 20° about x: the chicken's side and a bit of its back.
  const Eigen::Quaternionf q = Eigen::AngleAxisf(0.35f, Eigen::Vector3f::UnitX()) *
                               Eigen::AngleAxisf(0.87f, Eigen::Vector3f::UnitY());
  camera.quaternion = Eigen::Vector4f(q.w(), q.x(), q.y(), q.z());
  return camera;
}

// The CC0 chicken (a real textured mesh), centred and scaled into the unit ball.
struct TexturedMesh {
  Mesh mesh;
  PlanarMap texture;  // in [−1, 1], as the renderer samples it
};

TexturedMesh chicken() {
  TexturedMesh t;
  t.mesh = read_mesh(test::data_path("real/chicken/chicken.obj")).mesh;
  MeshArrays arrays = extract_mesh_arrays(t.mesh);
  const Eigen::RowVector3f centre = arrays.vertices.colwise().mean();
  arrays.vertices.rowwise() -= centre;
  arrays.vertices /= arrays.vertices.rowwise().norm().maxCoeff();
  set_mesh_vertices(t.mesh, arrays.vertices);
  t.texture = texture_from_image(read_image(test::data_path("real/chicken/chicken.jpg")));
  return t;
}

struct Photo {
  Image photo, mask;
  std::vector<float> depth;  // per pixel: NDC z of the visible surface, −inf where none
};

// Our renderer's picture of the textured mesh: what the dataset tool would write.
Photo render_photo(const TexturedMesh& t, const WeakPerspectiveCamera<float>& camera) {
  const MeshArrays arrays = extract_mesh_arrays(t.mesh);
  const MatrixX3fR ndc = project(camera, arrays.vertices);
  render::RenderSettings settings;
  settings.width = settings.height = kPhotoSize;
  settings.soft_silhouette = false;
  render::Renderer renderer(settings);
  const render::RenderResult& r = renderer.render(ndc, arrays, t.texture);
  Photo p{Image(kPhotoSize, kPhotoSize, 3), r.hard_mask, {}};
  p.depth.assign(r.face.size(), -std::numeric_limits<float>::infinity());
  for (size_t i = 0; i < r.face.size(); ++i) {
    for (int c = 0; c < 3; ++c) p.photo.pixels[3 * i + c] = image_value(r.image.pixels[3 * i + c]);
    if (r.face[i] < 0) continue;
    float z = 0;
    for (int k = 0; k < 3; ++k) z += r.barycentrics[3 * i + k] * ndc(arrays.faces(r.face[i], k), 2);
    p.depth[i] = z;
  }
  return p;
}

}  // namespace

TEST_CASE("texture projection of a rendered real mesh: photo colours on visible texels") {
  const TexturedMesh t = chicken();
  const WeakPerspectiveCamera<float> camera = side_camera();
  const Photo p = render_photo(t, camera);
  TextureProjectionOptions options;
  options.width = options.height = kTextureSize;
  options.rows = TexelRows::corner_aligned;  // the renderer's texel rows
  const ProjectedTexture projected =
      project_photo_to_texture(t.mesh, camera, p.photo, p.mask, options);
  REQUIRE(projected.filled_texels > 1000);
  CHECK(projected.filled_texels <= projected.visible_texels);
  CHECK(projected.visible_texels <= projected.covered_texels);

  double error_sum = 0;
  std::vector<float> errors;
  for (int row = 0; row < kTextureSize; ++row) {
    for (int col = 0; col < kTextureSize; ++col) {
      if (projected.texture.at(col, row, 3) == 0.0f) {
        for (int c = 0; c < 3; ++c) REQUIRE(projected.texture.at(col, row, c) == 0.0f);
        continue;
      }
      const Eigen::Vector2f uv =
          texel_center_uv(col, row, kTextureSize, kTextureSize, options.rows);
      float truth[3];
      sample_bilinear(t.texture, bilinear_tap(uv.x(), uv.y(), t.texture.width, t.texture.height),
                      truth);
      float e = 0;
      for (int c = 0; c < 3; ++c)
        e += std::abs(projected.texture.at(col, row, c) - image_value(truth[c]));
      errors.push_back(e / 3);
      error_sum += e / 3;
    }
  }
  std::sort(errors.begin(), errors.end());
  const double mean = error_sum / double(errors.size());
  const float p90 = errors[errors.size() * 9 / 10];
  MESSAGE("chicken: ", projected.filled_texels, " texels filled of ", projected.covered_texels,
          " covered; colour error mean ", mean, ", 90th percentile ", p90);
  CHECK(mean < 0.03);
  CHECK(p90 < 0.06f);
}

TEST_CASE("texture projection never fills back-facing or depth-occluded texels") {
  const TexturedMesh t = chicken();
  const WeakPerspectiveCamera<float> camera = side_camera();
  const Photo p = render_photo(t, camera);
  TextureProjectionOptions options;
  options.width = options.height = kTextureSize;
  options.rows = TexelRows::corner_aligned;
  TextureProjector projector(t.mesh, options);
  const ProjectedTexture projected =
      projector.project(projector.mesh().vertices, camera, p.photo, p.mask);

  // Independent verdicts per atlas sample: back-facing from the NDC normal, occluded from the
  // renderer's z-buffer (a nearer surface over the whole 3×3 pixel neighbourhood of the point).
  const MeshArrays& m = projector.mesh();
  const MatrixX3fR ndc = project(camera, m.vertices);
  const MatrixX3fR points = sample_points(projector.atlas(), m.faces, ndc);
  constexpr float kDepthMargin = 0.05f;
  std::vector<int> verdict(size_t(kTextureSize) * kTextureSize, 0);  // bit 1: some sample seen
  int back_facing = 0, occluded = 0;
  std::vector<char> hidden(size_t(kTextureSize) * kTextureSize, 1);
  for (size_t i = 0; i < projector.atlas().texel.size(); ++i) {
    const int f = projector.atlas().face[i];
    const Eigen::Vector3f a = ndc.row(m.faces(f, 0)), b = ndc.row(m.faces(f, 1)),
                          c = ndc.row(m.faces(f, 2));
    const bool back = (b - a).cross(c - a).z() < 0;
    const int col = int(std::lround(0.5f * (points(Eigen::Index(i), 0) + 1) * kPhotoSize - 0.5f));
    const int row = int(std::lround(0.5f * (1 - points(Eigen::Index(i), 1)) * kPhotoSize - 0.5f));
    bool covered_nearer = col >= 1 && row >= 1 && col < kPhotoSize - 1 && row < kPhotoSize - 1;
    for (int dy = -1; dy <= 1 && covered_nearer; ++dy) {
      for (int dx = -1; dx <= 1 && covered_nearer; ++dx) {
        covered_nearer = p.depth[size_t(row + dy) * kPhotoSize + col + dx] >
                         points(Eigen::Index(i), 2) + kDepthMargin;
      }
    }
    back_facing += back;
    occluded += !back && covered_nearer;
    if (!back && !covered_nearer) hidden[size_t(projector.atlas().texel[i])] = 0;
  }
  int wrongly_filled = 0, hidden_texels = 0;
  for (size_t texel = 0; texel < hidden.size(); ++texel) {
    if (!hidden[texel]) continue;
    ++hidden_texels;
    wrongly_filled += projected.texture.pixels[4 * texel + 3] > 0.0f;
  }
  MESSAGE("samples: ", back_facing, " back-facing, ", occluded, " occluded by a nearer surface; ",
          hidden_texels, " texels hidden");
  REQUIRE(occluded > 100);  // the view really has self-occlusion
  CHECK(wrongly_filled == 0);
}

TEST_CASE("texture projection: a second object in front blocks the texels behind it") {
  // The template sphere with a small unmapped sphere (zero-area UVs) in front of its centre.
  Mesh scene = make_template_sphere(16);
  const Mesh ball = make_template_sphere(8);
  std::vector<Mesh::VertexHandle> added;
  const Eigen::Vector3f ball_centre(0, 0, 1.6f);  // in front: NDC z = −z_cam, camera looks at +z
  constexpr float kBallRadius = 0.3f;
  for (const auto v : ball.vertices()) {
    const auto q = ball.point(v);
    added.push_back(scene.add_vertex(Mesh::Point(q[0] * kBallRadius + ball_centre.x(),
                                                 q[1] * kBallRadius + ball_centre.y(),
                                                 q[2] * kBallRadius + ball_centre.z())));
  }
  for (const auto f : ball.faces()) {
    std::vector<Mesh::VertexHandle> corners;
    for (const auto v : ball.fv_range(f)) corners.push_back(added[size_t(v.idx())]);
    const auto face = scene.add_face(corners);
    for (const auto h : scene.fh_range(face)) scene.set_texcoord2D(h, Mesh::TexCoord2D(0, 0));
  }
  WeakPerspectiveCamera<float> camera;
  camera.scale = 0.6f;
  // Identity rotation: NDC z = −z, so the viewer is at −z: put the ball at z < 0.
  const Eigen::Quaternionf q(Eigen::AngleAxisf(float(M_PI), Eigen::Vector3f::UnitY()));
  camera.quaternion = Eigen::Vector4f(q.w(), q.x(), q.y(), q.z());
  const MeshArrays arrays = extract_mesh_arrays(scene);
  const MatrixX3fR ndc = project(camera, arrays.vertices);
  const Eigen::Vector3f ball_ndc = project(camera, MatrixX3fR(ball_centre.transpose())).row(0);
  REQUIRE(ball_ndc.z() > 0.9f);  // the ball is nearer the viewer than the sphere's front

  // A photo that is foreground everywhere: only visibility decides.
  Image photo(128, 128, 3), mask(128, 128, 1);
  std::fill(photo.pixels.begin(), photo.pixels.end(), 0.5f);
  std::fill(mask.pixels.begin(), mask.pixels.end(), 1.0f);
  TextureProjectionOptions options;
  options.width = options.height = 128;
  TextureProjector projector(scene, options);
  const ProjectedTexture projected = projector.project(arrays.vertices, camera, photo, mask);
  const MatrixX3fR points = sample_points(projector.atlas(), arrays.faces, ndc);
  const float shadow = camera.scale * kBallRadius;  // NDC radius of the ball's disc
  int blocked = 0, open = 0, open_filled = 0;
  for (size_t i = 0; i < projector.atlas().texel.size(); ++i) {
    const Eigen::Vector3f pt = points.row(Eigen::Index(i));
    const float d = (pt.head<2>() - ball_ndc.head<2>()).norm();
    const bool filled = projected.texture.pixels[4 * size_t(projector.atlas().texel[i]) + 3] > 0;
    if (d < 0.9f * shadow) {
      ++blocked;
      CHECK_FALSE(filled);
    } else if (d > 1.1f * shadow && pt.z() > 0.1f) {  // clearly front-facing on the unit sphere
      ++open;
      open_filled += filled;
    }
  }
  REQUIRE(blocked > 50);
  CHECK(open_filled == open);
}

TEST_CASE("texture projection rejects mismatched inputs") {
  const Mesh sphere = make_template_sphere(16);
  Image photo(64, 64, 3), mask(32, 32, 1);
  CHECK_THROWS_AS(project_photo_to_texture(sphere, WeakPerspectiveCamera<float>(), photo, mask),
                  Error);
  TextureProjectionOptions tiny;
  tiny.width = 1;
  Image mask64(64, 64, 1);
  CHECK_THROWS_AS(
      project_photo_to_texture(sphere, WeakPerspectiveCamera<float>(), photo, mask64, tiny), Error);
}
