#include "core/render/renderer.h"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>

#include "geometry/camera.h"
#include "geometry/error.h"
#include "geometry/mesh_io.h"
#include "geometry/mesh_map_decoder.h"
#include "geometry/npy.h"
#include "geometry/template_sphere.h"
#include "tests/support/naive_rasterizer.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::render;

namespace {

// Soft mask against the double-precision per-pixel reference.
constexpr float kSoftMaskTolerance = 4e-6f;

// A texture without sharp texel-to-texel slope changes, so that finite differences through the
// bilinear lookup are not dominated by its kinks.
PlanarMap smooth_texture(int size) {
  PlanarMap t(3, size, size);
  const double pi = std::acos(-1.0);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const double u = (x + 0.5) / size, v = 1.0 - double(y) / (size - 1);
      t.at(0, y, x) = float(std::sin(2 * pi * u) * 0.8);
      t.at(1, y, x) = float(std::cos(2 * pi * (u + v)) * 0.6);
      t.at(2, y, x) = float(2 * v - 1);
    }
  }
  return t;
}

WeakPerspectiveCamera<float> test_camera() {
  WeakPerspectiveCamera<float> camera;
  camera.scale = 0.7f;
  camera.tx = 0.05f;
  camera.ty = -0.03f;
  camera.quaternion = Eigen::Vector4f(0.6124f, 0.3536f, -0.6124f, 0.3536f);
  return camera;
}

struct Scene {
  std::string name;
  MeshArrays mesh;  // vertices in object space
};

// The template, the template deformed by the official generator's mesh map, and a real mesh
// (the CC0 chicken, normalised into the unit ball).
std::vector<Scene> scenes() {
  const Mesh sphere = make_template_sphere(16);
  std::vector<Scene> result;
  result.push_back({"template", extract_mesh_arrays(sphere)});
  const MeshMapDecoder decoder(sphere, 32, 32);
  const NpyArray<float> maps = read_npy_float32(test::data_path("oracle/expected_mesh_map.npy"));
  PlanarMap map(3, 32, 32);
  std::copy_n(maps.values.begin(), 3 * 32 * 32, map.values.data());
  Scene deformed{"deformed template", extract_mesh_arrays(sphere)};
  deformed.mesh.vertices = decoder.vertices(map);
  result.push_back(deformed);
  Scene chicken{"chicken",
                extract_mesh_arrays(read_mesh(test::data_path("real/chicken/chicken.obj")).mesh)};
  const Eigen::RowVector3f centre = chicken.mesh.vertices.colwise().mean();
  chicken.mesh.vertices.rowwise() -= centre;
  chicken.mesh.vertices /= chicken.mesh.vertices.rowwise().norm().maxCoeff();
  result.push_back(chicken);
  return result;
}

MatrixX3fR project_scene(const Scene& scene) { return project(test_camera(), scene.mesh.vertices); }

Image random_image(int w, int h, int c, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> normal;
  Image image(w, h, c);
  for (float& x : image.pixels) x = normal(rng);
  return image;
}

// One front-facing triangle (CCW in NDC, normal +z towards the viewer) with UVs inside the map.
struct OneTriangle {
  MeshArrays mesh;
  MatrixX3fR ndc;
};

OneTriangle one_triangle() {
  OneTriangle t;
  t.mesh.vertices.resize(3, 3);
  t.mesh.faces.resize(1, 3);
  t.mesh.faces << 0, 1, 2;
  t.mesh.face_uvs.resize(1, 3);
  t.mesh.face_uvs << 0, 1, 2;
  t.mesh.uvs.resize(3, 2);
  t.mesh.uvs << 0.1f, 0.2f, 0.4f, 0.2f, 0.1f, 0.9f;
  t.ndc.resize(3, 3);
  t.ndc << -0.5f, -0.5f, 0.0f, 0.5f, -0.5f, 0.0f, -0.5f, 0.5f, 0.0f;
  return t;
}

}  // namespace

TEST_CASE("one triangle: coverage at pixel centres, culling, barycentric UVs, background 0") {
  const OneTriangle t = one_triangle();
  const MeshArrays& tri = t.mesh;
  const MatrixX3fR& ndc = t.ndc;
  const PlanarMap texture = smooth_texture(32);
  RenderSettings settings;
  settings.width = settings.height = 8;
  Renderer renderer(settings);
  const RenderResult& r = renderer.render(ndc, tri, texture);
  // Pixel centres at ±1/8, ±3/8, …: the triangle x, y ≥ −0.5, x + y ≤ 0 covers 10 of them.
  float covered = 0;
  for (const float m : r.hard_mask.pixels) covered += m;
  CHECK(covered == 10);
  CHECK(r.face[size_t(7 * 8 + 2)] == -1);  // col 2, row 7: (−3/8, −7/8) is below y = −0.5: outside
  const int pixel = 5 * 8 + 2;             // col 2, row 5: (−3/8, −3/8)
  REQUIRE(r.face[size_t(pixel)] == 0);
  const Eigen::Vector3f w = renderer.barycentrics(2, 5);
  CHECK(w.sum() == doctest::Approx(1.0f));
  CHECK(renderer.barycentrics(2, 7) == Eigen::Vector3f::Zero());
  CHECK_THROWS_AS(renderer.barycentrics(8, 0), Error);
  const Eigen::Vector2f uv = w[0] * tri.uvs.row(0).transpose() + w[1] * tri.uvs.row(1).transpose() +
                             w[2] * tri.uvs.row(2).transpose();
  float expected[3];
  sample_bilinear(texture, bilinear_tap(uv.x(), uv.y(), 32, 32), expected);
  for (int c = 0; c < 3; ++c) CHECK(r.image.at(2, 5, c) == doctest::Approx(expected[c]));
  CHECK(r.image.at(7, 0, 0) == 0.0f);
  CHECK(r.soft_mask.at(2, 5, 0) == 1.0f);
  CHECK(r.soft_mask.at(7, 0, 0) == 0.0f);  // far from the triangle: exp(−7000·d²) underflows

  // Clockwise in NDC: culled by the hard pass, still seen by the soft pass.
  MatrixX3fR flipped = ndc;
  flipped.row(1).swap(flipped.row(2));
  const RenderResult& back = renderer.render(flipped, tri, texture);
  float back_covered = 0;
  for (const float m : back.hard_mask.pixels) back_covered += m;
  CHECK(back_covered == 0);
  CHECK(back.soft_mask.at(2, 5, 0) == 1.0f);
}

TEST_CASE("the nearer face (larger z) wins the depth test") {
  MeshArrays two;
  two.vertices.resize(6, 3);
  two.faces.resize(2, 3);
  two.faces << 0, 1, 2, 3, 4, 5;
  two.face_uvs.resize(2, 3);
  two.face_uvs << 0, 0, 0, 1, 1, 1;
  two.uvs.resize(2, 2);
  two.uvs << 0.25f, 0.5f, 0.75f, 0.5f;
  MatrixX3fR ndc(6, 3);
  ndc << -1, -1, 0.2f, 1, -1, 0.2f, -1, 1, 0.2f,  // face 0 at z = 0.2
      -1, -1, 0.5f, 1, -1, 0.5f, -1, 1, 0.5f;     // face 1 at z = 0.5: in front
  RenderSettings settings;
  settings.width = settings.height = 4;
  Renderer renderer(settings);
  const PlanarMap texture = smooth_texture(16);
  CHECK(renderer.render(ndc, two, texture).face[0] == 1);
  ndc.col(2).head(3).setConstant(0.9f);
  CHECK(renderer.render(ndc, two, texture).face[0] == 0);
}

TEST_CASE("binned renderer equals the per-pixel reference on real meshes") {
  const PlanarMap texture = smooth_texture(64);
  for (const Scene& scene : scenes()) {
    const MatrixX3fR ndc = project_scene(scene);
    Renderer renderer;
    const RenderResult& ours = renderer.render(ndc, scene.mesh, texture);
    const test::NaiveRender naive = test::naive_render(ndc, scene.mesh, texture, 256, 256);
    CHECK(ours.face == naive.face);
    float image_error = 0, soft_error = 0, covered = 0;
    for (size_t i = 0; i < ours.image.pixels.size(); ++i) {
      image_error = std::max(image_error, std::abs(ours.image.pixels[i] - naive.image.pixels[i]));
    }
    for (size_t i = 0; i < ours.soft_mask.pixels.size(); ++i) {
      soft_error =
          std::max(soft_error, std::abs(ours.soft_mask.pixels[i] - naive.soft_mask.pixels[i]));
      covered += ours.hard_mask.pixels[i];
    }
    MESSAGE(scene.name << ": " << covered << " covered pixels, max |Δimage| " << image_error
                       << ", max |Δsoft| " << soft_error);
    CHECK(covered > 5000);
    CHECK(image_error < 1e-6f);  // the same arithmetic, contracted into FMAs differently
    // Up to 30 float miss factors per pixel, each from a ≤ 3-ulp vector exp (span_kernels.h).
    CHECK(soft_error < kSoftMaskTolerance);
  }
}

TEST_CASE("renderer results do not depend on the thread count") {
  const PlanarMap texture = smooth_texture(64);
  const Scene scene = scenes()[1];
  const MatrixX3fR ndc = project_scene(scene);
  RenderSettings one, two;
  one.threads = 1;
  two.threads = 2;
  Renderer r1(one), r2(two);
  CHECK(r1.render(ndc, scene.mesh, texture).image.pixels ==
        r2.render(ndc, scene.mesh, texture).image.pixels);
  CHECK(r1.result().soft_mask.pixels == r2.result().soft_mask.pixels);
  const Image g = random_image(256, 256, 3, 5), s = random_image(256, 256, 1, 6);
  const RenderGradient a = r1.backward(g, &s);
  const RenderGradient& b = r2.backward(g, &s);
  CHECK((a.ndc - b.ndc).cwiseAbs().maxCoeff() <= 1e-4f * a.ndc.cwiseAbs().maxCoeff());
}

TEST_CASE("a backward in a smaller OpenMP team than its forward's gives the one-thread result") {
  // The forward counts the texture-gradient sort per thread of its team; a backward called from
  // inside a parallel region runs in a team of one and must count again, not reuse those counts.
  const PlanarMap texture = smooth_texture(64);
  const Scene scene = scenes()[1];
  const MatrixX3fR ndc = project_scene(scene);
  RenderSettings one, two;
  one.threads = 1;
  two.threads = 2;
  Renderer single(one), nested(two);
  const Image g = random_image(256, 256, 3, 25), s = random_image(256, 256, 1, 26);
  single.render(ndc, scene.mesh, texture);
  const RenderGradient expected = single.backward(g, &s);
  nested.render(ndc, scene.mesh, texture);
  RenderGradient inside;
#pragma omp parallel num_threads(2)
  {
#pragma omp single
    inside = nested.backward(g, &s);
  }
  CHECK(inside.texture.values == expected.texture.values);
  CHECK(inside.ndc == expected.ndc);
}

TEST_CASE("a renderer reused for another pose gives the gradients of a fresh one") {
  // The backward zeroes and sums only the texels it touched last time: a second pose that
  // touches other texels must not see the first one's.
  const PlanarMap texture = smooth_texture(64);
  const std::vector<Scene> all = scenes();
  RenderSettings two_threads;
  two_threads.threads = 2;
  Renderer reused(two_threads), fresh(two_threads);
  const Image g = random_image(256, 256, 3, 15), s = random_image(256, 256, 1, 16);
  reused.render(project_scene(all[0]), all[0].mesh, texture);
  reused.backward(g, &s);
  reused.render(project_scene(all[2]), all[2].mesh, texture);
  fresh.render(project_scene(all[2]), all[2].mesh, texture);
  CHECK(reused.backward(g, &s).texture.values == fresh.backward(g, &s).texture.values);
  CHECK(reused.backward(g, &s).ndc == fresh.backward(g, &s).ndc);
}

TEST_CASE("texture gradient is the exact adjoint of the hard render") {
  const PlanarMap texture = smooth_texture(64);
  for (const Scene& scene : scenes()) {
    Renderer renderer;
    const RenderResult& r = renderer.render(project_scene(scene), scene.mesh, texture);
    const Image g = random_image(256, 256, 3, 9);
    double lhs = 0;
    for (size_t i = 0; i < g.pixels.size(); ++i) lhs += double(g.pixels[i]) * r.image.pixels[i];
    const RenderGradient& grad = renderer.backward(g, nullptr);
    const double rhs = grad.texture.values.cast<double>().dot(texture.values.cast<double>());
    CHECK(lhs == doctest::Approx(rhs).epsilon(1e-5));
  }
}

namespace {

// Central differences of L = Σ G·image + Σ S·soft w.r.t. NDC x or y of `vertex`, over the pixels
// whose visible face and soft face list stay the same at ±h (elsewhere the render jumps, and
// DIB-R's gradient by design ignores jumps). Returns (numeric, analytic).
// The finite-difference tests render at this size: the per-pixel reference is slow.
constexpr int kCheckSize = 128;

// Σ G·(image₊ − image₋) + Σ S·(soft₊ − soft₋) over the pixels whose visible face and soft face
// list are the same in all three renders (elsewhere the render jumps, and DIB-R's gradient by
// design ignores jumps); G and S are zeroed elsewhere, for the matching analytic gradient.
double stable_difference(const test::NaiveRender& r0, const test::NaiveRender& rp,
                         const test::NaiveRender& rm, Image& g_image, Image& g_soft) {
  double difference = 0;
  for (size_t p = 0; p < r0.face.size(); ++p) {
    const bool hard_stable = r0.face[p] == rp.face[p] && r0.face[p] == rm.face[p];
    const bool soft_stable = hard_stable && r0.soft_faces[p] == rp.soft_faces[p] &&
                             r0.soft_faces[p] == rm.soft_faces[p] &&
                             r0.soft_inside[p] == rp.soft_inside[p] &&
                             r0.soft_inside[p] == rm.soft_inside[p];
    for (int c = 0; c < 3; ++c) {
      const size_t i = p * 3 + size_t(c);
      if (!hard_stable) g_image.pixels[i] = 0;
      difference += double(g_image.pixels[i]) * (double(rp.image.pixels[i]) - rm.image.pixels[i]);
    }
    if (!soft_stable) g_soft.pixels[p] = 0;
    difference +=
        double(g_soft.pixels[p]) * (double(rp.soft_mask.pixels[p]) - rm.soft_mask.pixels[p]);
  }
  return difference;
}

const RenderGradient& render_backward(Renderer& renderer, const MatrixX3fR& ndc, const Scene& scene,
                                      const PlanarMap& texture, const Image& g_image,
                                      const Image& g_soft) {
  renderer.render(ndc, scene.mesh, texture);
  return renderer.backward(g_image, &g_soft);
}

Renderer check_renderer() {
  RenderSettings settings;
  settings.width = settings.height = kCheckSize;
  return Renderer(settings);
}

// Central difference and analytic derivative w.r.t. NDC coordinate `axis` of `vertex`.
std::pair<double, double> ndc_derivative(const Scene& scene, const MatrixX3fR& ndc,
                                         const test::NaiveRender& r0, const PlanarMap& texture,
                                         int vertex, int axis, Image g_image, Image g_soft,
                                         float h) {
  MatrixX3fR plus = ndc, minus = ndc;
  plus(vertex, axis) += h;
  minus(vertex, axis) -= h;
  const int n = kCheckSize;
  const double difference = stable_difference(
      r0, test::naive_render(plus, scene.mesh, texture, n, n, true),
      test::naive_render(minus, scene.mesh, texture, n, n, true), g_image, g_soft);
  Renderer renderer = check_renderer();
  const RenderGradient& grad = render_backward(renderer, ndc, scene, texture, g_image, g_soft);
  return {difference / (2.0 * h), double(grad.ndc(vertex, axis))};
}

}  // namespace

TEST_CASE("image and soft-mask gradients w.r.t. 2D vertex positions pass finite differences") {
  const PlanarMap texture = smooth_texture(64);
  for (const Scene& scene : scenes()) {
    const MatrixX3fR ndc = project_scene(scene);
    const int n = kCheckSize;
    const Image g_image = random_image(n, n, 3, 21), g_soft = random_image(n, n, 1, 22);
    // Three vertices of visible faces and three of faces next to the silhouette (where the soft
    // mask is between 0 and 1), spread over the image.
    const test::NaiveRender r = test::naive_render(ndc, scene.mesh, texture, n, n, true);
    std::vector<int> visible, silhouette, vertices;
    for (size_t p = 0; p < r.face.size(); ++p) {
      if (r.face[p] >= 0) visible.push_back(scene.mesh.faces(r.face[p], 0));
      const float soft = r.soft_mask.pixels[p];
      if (r.face[p] < 0 && soft > 0.2f && soft < 0.8f) {
        silhouette.push_back(scene.mesh.faces(r.soft_faces[p].front(), 1));
      }
    }
    REQUIRE(visible.size() > 100);
    REQUIRE(silhouette.size() > 20);
    for (size_t k = 1; k <= 2; ++k) {
      vertices.push_back(visible[k * visible.size() / 3]);
      vertices.push_back(silhouette[k * silhouette.size() / 3]);
    }

    for (const int v : vertices) {
      for (int axis = 0; axis < 2; ++axis) {
        const auto [numeric, analytic] =
            ndc_derivative(scene, ndc, r, texture, v, axis, g_image, g_soft, 2e-4f);
        MESSAGE(scene.name << " vertex " << v << " axis " << axis << ": numeric " << numeric
                           << ", analytic " << analytic);
        CHECK(analytic == doctest::Approx(numeric).epsilon(2e-2).scale(1.0));
      }
    }
  }
}

TEST_CASE("render gradients chained through the camera pass finite differences") {
  const PlanarMap texture = smooth_texture(64);
  const int n = kCheckSize;
  for (const Scene& scene : {scenes()[1], scenes()[2]}) {
    const WeakPerspectiveCamera<float> camera = test_camera();
    const MatrixX3fR ndc = project(camera, scene.mesh.vertices);
    const test::NaiveRender r0 = test::naive_render(ndc, scene.mesh, texture, n, n, true);
    const Image g_image = random_image(n, n, 3, 31), g_soft = random_image(n, n, 1, 32);
    const float h = 1e-4f;
    for (int parameter = 0; parameter < 7; ++parameter) {
      Eigen::Matrix<float, 7, 1> plus = camera.to_vector(), minus = plus;
      plus[parameter] += h;
      minus[parameter] -= h;
      Image gi = g_image, gs = g_soft;
      const double difference = stable_difference(
          r0,
          test::naive_render(
              project(WeakPerspectiveCamera<float>::from_vector(plus), scene.mesh.vertices),
              scene.mesh, texture, n, n, true),
          test::naive_render(
              project(WeakPerspectiveCamera<float>::from_vector(minus), scene.mesh.vertices),
              scene.mesh, texture, n, n, true),
          gi, gs);
      Renderer renderer = check_renderer();
      const RenderGradient& grad = render_backward(renderer, ndc, scene, texture, gi, gs);
      const double analytic =
          project_backward(camera, scene.mesh.vertices, grad.ndc).camera[parameter];
      const double numeric = difference / (2.0 * h);
      MESSAGE(scene.name << " camera parameter " << parameter << ": numeric " << numeric
                         << ", analytic " << analytic);
      CHECK(analytic == doctest::Approx(numeric).epsilon(3e-2).scale(1.0));
    }
  }
}

TEST_CASE("degenerate and non-finite faces are skipped and counted, without NaN") {
  Scene scene = scenes()[0];
  MatrixX3fR ndc = project_scene(scene);
  ndc.row(scene.mesh.faces(10, 0)) = ndc.row(scene.mesh.faces(10, 1));  // zero-area faces
  ndc(scene.mesh.faces(300, 2), 0) = std::numeric_limits<float>::quiet_NaN();
  ndc(scene.mesh.faces(500, 1), 1) = std::numeric_limits<float>::infinity();
  Renderer renderer;
  const PlanarMap texture = smooth_texture(32);
  const RenderResult& r = renderer.render(ndc, scene.mesh, texture);
  CHECK(r.degenerate_faces >= 3);
  for (const float x : r.image.pixels) REQUIRE(std::isfinite(x));
  for (const float x : r.soft_mask.pixels) REQUIRE(std::isfinite(x));
  const RenderGradient& g =
      renderer.backward(random_image(256, 256, 3, 1), &r.soft_mask);  // any finite gradient
  CHECK(g.ndc.allFinite());
  CHECK(g.texture.values.allFinite());

  // A zero camera scale collapses every face to a point: all degenerate, an empty render.
  WeakPerspectiveCamera<float> flat = test_camera();
  flat.scale = 0;
  const RenderResult& empty =
      renderer.render(project(flat, scene.mesh.vertices), scene.mesh, texture);
  CHECK(empty.degenerate_faces == int(scene.mesh.faces.rows()));
  for (const float m : empty.hard_mask.pixels) CHECK(m == 0.0f);
}

TEST_CASE("renderer rejects mismatched inputs with a clear error") {
  Scene scene = scenes()[0];
  Renderer renderer;
  const MatrixX3fR too_few = project_scene(scene).topRows(10);
  const PlanarMap texture = smooth_texture(16);
  CHECK_THROWS_AS(renderer.render(too_few, scene.mesh, texture), Error);
  CHECK_THROWS_AS(renderer.backward(Image(256, 256, 3), nullptr), Error);  // no render yet
  renderer.render(project_scene(scene), scene.mesh, texture);
  CHECK_THROWS_AS(renderer.backward(Image(128, 256, 3), nullptr), Error);
  // Texel indices are kept in 16 bits (CompactTap).
  const PlanarMap too_wide(1, 2, 1 << 17);
  CHECK_THROWS_AS(renderer.render(project_scene(scene), scene.mesh, too_wide), Error);
}

TEST_CASE("non-square images match the reference and 1024x1024 covers the analytic area") {
  const PlanarMap texture = smooth_texture(64);
  const Scene scene = scenes()[0];
  const MatrixX3fR ndc = project_scene(scene);
  RenderSettings wide;
  wide.width = 96;
  wide.height = 64;
  Renderer renderer(wide);
  const RenderResult& ours = renderer.render(ndc, scene.mesh, texture);
  const test::NaiveRender naive = test::naive_render(ndc, scene.mesh, texture, 96, 64);
  CHECK(ours.face == naive.face);
  float soft_error = 0;
  for (size_t i = 0; i < ours.soft_mask.pixels.size(); ++i) {
    soft_error =
        std::max(soft_error, std::abs(ours.soft_mask.pixels[i] - naive.soft_mask.pixels[i]));
  }
  CHECK(soft_error < kSoftMaskTolerance);

  RenderSettings large;
  large.width = large.height = 1024;
  Renderer big(large);
  const RenderResult& r = big.render(ndc, scene.mesh, texture);
  double covered = 0;
  for (const float m : r.hard_mask.pixels) covered += m;
  // A unit sphere at scale 0.7 covers the disc of radius 0.7 NDC, less the polygon's shortfall.
  const double disc = std::acos(-1.0) * 0.35 * 0.35 * 1024 * 1024;
  CHECK(covered / disc == doctest::Approx(0.99).epsilon(0.01));
}

TEST_CASE("Lambert shading scales the colour towards the texture's black") {
  const OneTriangle t = one_triangle();
  const MeshArrays& tri = t.mesh;
  const MatrixX3fR& ndc = t.ndc;
  RenderSettings settings;
  settings.width = settings.height = 8;
  settings.soft_silhouette = false;
  settings.shading = true;
  settings.lambert.light_direction = Eigen::Vector3f(1, 0, 0);  // grazing: shade = ambient
  const float ambient = settings.lambert.ambient;
  PlanarMap texture(3, 4, 4);
  // Channels: black, white and mid grey in the network's [−1, 1] range.
  texture.values.segment(0, 16).setConstant(-1.0f);
  texture.values.segment(16, 16).setConstant(1.0f);
  texture.values.segment(32, 16).setConstant(0.0f);
  const int col = 2, row = 5;
  {
    Renderer renderer(settings);
    const RenderResult& r = renderer.render(ndc, tri, texture);
    REQUIRE(r.face[size_t(row * 8 + col)] == 0);
    CHECK(r.image.at(col, row, 0) == doctest::Approx(-1.0f));  // black stays black
    CHECK(r.image.at(col, row, 1) == doctest::Approx(-1.0f + 2.0f * ambient));
    CHECK(r.image.at(col, row, 2) == doctest::Approx(-1.0f + ambient));
  }
  settings.lambert.black = 0.0f;  // [0, 1] textures (dataset rendering of assets)
  Renderer renderer(settings);
  const RenderResult& r = renderer.render(ndc, tri, texture);
  CHECK(r.image.at(col, row, 1) == doctest::Approx(ambient));
  CHECK(r.image.at(col, row, 2) == doctest::Approx(0.0f));
}
