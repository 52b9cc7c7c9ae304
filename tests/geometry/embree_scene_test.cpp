// EmbreeScene, surface_visibility and uv_atlas: the pieces of the texture projection.
#include "geometry/embree_scene.h"

#include <doctest/doctest.h>

#include "geometry/error.h"
#include "geometry/surface_visibility.h"
#include "geometry/template_sphere.h"
#include "geometry/uv_atlas.h"

using namespace meshinv;

namespace {

// Two parallel unit squares (2 triangles each), the "front" one at z = `front_z` and offset in x
// by `front_x`, the back one at z = 0; NDC (larger z nearer the viewer).
MatrixX3fR two_squares(float front_x, float front_z) {
  MatrixX3fR v(8, 3);
  v << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0,  //
      front_x, 0, front_z, front_x + 1, 0, front_z, front_x + 1, 1, front_z, front_x, 1, front_z;
  return v;
}

MatrixX3iR two_square_faces() {
  MatrixX3iR f(4, 3);
  f << 0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7;
  return f;
}

}  // namespace

TEST_CASE("embree visibility: a square in front hides the one behind and a refit moves it") {
  EmbreeScene scene(two_squares(0.5f, 0.5f), two_square_faces());
  CHECK(scene.face_count() == 4);
  MatrixX3fR points(4, 3);
  points << 0.25f, 0.5f, 0.0f,  // back square, left of the front one: seen
      0.75f, 0.5f, 0.0f,        // back square, under the front one: hidden
      0.75f, 0.5f, 0.5f,        // on the front square itself: seen (its own face is not in front)
      0.75f, 0.5f, -0.2f;       // behind everything: hidden
  const float tolerance = visibility_tolerance(scene);
  CHECK(tolerance == doctest::Approx(1e-3 * std::sqrt(1.5 * 1.5 + 1 + 0.25)).epsilon(1e-4));
  std::vector<unsigned char> seen = unoccluded_in_ndc(scene, points, tolerance);
  CHECK(seen == std::vector<unsigned char>{1, 0, 1, 0});

  // Move the front square out of the way: a refit, same topology.
  scene.set_vertices(two_squares(3.0f, 0.5f));
  points(2, 0) = 3.75f;
  seen = unoccluded_in_ndc(scene, points, visibility_tolerance(scene));
  CHECK(seen == std::vector<unsigned char>{1, 1, 1, 0});  // the last one is behind the back square

  // More points than one packet, and a partial last packet.
  MatrixX3fR many(37, 3);
  for (int i = 0; i < 37; ++i) many.row(i) << 0.01f + 0.02f * i, 0.5f, 0.0f;
  scene.set_vertices(two_squares(0.5f, 0.5f));
  seen = unoccluded_in_ndc(scene, many, visibility_tolerance(scene));
  for (int i = 0; i < 37; ++i) CHECK(seen[size_t(i)] == (many(i, 0) < 0.5f ? 1 : 0));
}

TEST_CASE("embree scene rejects bad meshes") {
  MatrixX3iR bad = two_square_faces();
  bad(3, 2) = 8;
  CHECK_THROWS_AS(EmbreeScene(two_squares(0, 1), bad), Error);
  EmbreeScene scene(two_squares(0, 1), two_square_faces());
  CHECK_THROWS_AS(scene.set_vertices(MatrixX3fR::Zero(5, 3)), Error);
  MatrixX3fR nan = two_squares(0, 1);
  nan(2, 1) = std::nanf("");
  CHECK_THROWS_AS(scene.set_vertices(nan), Error);
}

TEST_CASE("uv atlas: every sample's barycentrics give back its texel centre") {
  const MeshArrays mesh = extract_mesh_arrays(make_template_sphere(16));
  for (const TexelRows rows : {TexelRows::pixel_centers, TexelRows::corner_aligned}) {
    const UvAtlasSamples atlas = rasterize_uv_atlas(mesh, 64, 48, rows);
    REQUIRE(atlas.texel.size() >= size_t(atlas.covered_texels));
    // The sphere's atlas covers the square except the gaps between the pole fans (half of the
    // two pole bands, 1/16 of the texels).
    CHECK(atlas.covered_texels > 0.9 * 64 * 48);
    float lowest_weight = 1, worst_error = 0;
    for (size_t i = 0; i < atlas.texel.size(); ++i) {
      const int f = atlas.face[i];
      Eigen::Vector2f uv = Eigen::Vector2f::Zero();
      for (int k = 0; k < 3; ++k) {
        lowest_weight = std::min(lowest_weight, atlas.barycentrics[i][k]);
        uv += atlas.barycentrics[i][k] * mesh.uvs.row(mesh.face_uvs(f, k)).transpose();
      }
      const Eigen::Vector2f centre =
          texel_center_uv(atlas.texel[i] % 64, atlas.texel[i] / 64, 64, 48, rows);
      worst_error = std::max(worst_error, (uv - centre).norm());
    }
    CHECK(lowest_weight >= -1e-6f);
    CHECK(worst_error < 1e-5f);
  }
  CHECK_THROWS_AS(rasterize_uv_atlas(mesh, 1, 8, TexelRows::pixel_centers), Error);
}
