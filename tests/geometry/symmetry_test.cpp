#include "geometry/symmetry.h"

#include <doctest/doctest.h>

#include <random>

#include "geometry/error.h"
#include "geometry/template_sphere.h"
#include "tests/test_support.h"

using namespace meshinv;

TEST_CASE("symmetry split of the 16-ring template is 225 negative, 32 zero, 225 positive") {
  const MeshArrays m = extract_mesh_arrays(make_template_sphere(16));
  const MirrorSymmetry s = find_mirror_symmetry(m.vertices);
  CHECK(s.negative.size() == 225);
  CHECK(s.zero.size() == 32);
  CHECK(s.positive.size() == 225);
  CHECK(s.independent().size() == 257);
  for (size_t i = 0; i < s.negative.size(); ++i) {
    const auto n = m.vertices.row(s.negative[i]), p = m.vertices.row(s.positive[i]);
    CHECK(p(0) == doctest::Approx(-n(0)).epsilon(1e-6));
    CHECK(p(1) == n(1));
    CHECK(p(2) == doctest::Approx(n(2)).epsilon(1e-6));
  }
}

TEST_CASE("symmetry split of the official templates matches the reference counts") {
  const MirrorSymmetry s16 =
      find_mirror_symmetry(extract_mesh_arrays(test::read_official_template(16)).vertices);
  CHECK(s16.independent().size() == 257);
  const MirrorSymmetry s31 =
      find_mirror_symmetry(extract_mesh_arrays(test::read_official_template(31)).vertices);
  CHECK(s31.negative.size() == 450);
  CHECK(s31.zero.size() == 62);
  CHECK(s31.independent().size() == 512);
}

TEST_CASE("symmetrized displacements are mirror images and the adjoint is exact") {
  const MeshArrays m = extract_mesh_arrays(make_template_sphere(16));
  const MirrorSymmetry s = find_mirror_symmetry(m.vertices);
  std::mt19937 rng(7);
  std::normal_distribution<float> normal;
  MatrixX3fR independent(257, 3), upstream(482, 3);
  for (float& x : independent.reshaped()) x = normal(rng);
  for (float& x : upstream.reshaped()) x = normal(rng);

  const MatrixX3fR full = symmetrize_displacements(s, independent);
  const MatrixX3fR deformed = m.vertices + full;
  MatrixX3fR mirrored = deformed;
  mirrored.col(0) *= -1.0f;
  // The deformed mesh is mirror-symmetric: every mirrored vertex is a vertex.
  const std::vector<int> mirror = test::match_rows(mirrored, deformed, 1e-5f);
  CHECK(std::count(mirror.begin(), mirror.end(), -1) == 0);
  for (const int z : s.zero) CHECK(full(z, 0) == 0.0f);

  // ⟨S x, y⟩ = ⟨x, Sᵀ y⟩ (S is linear, so this is its finite-difference check too).
  const double lhs = (full.cast<double>().array() * upstream.cast<double>().array()).sum();
  const MatrixX3fR adjoint = symmetrize_displacements_adjoint(s, upstream);
  const double rhs = (independent.cast<double>().array() * adjoint.cast<double>().array()).sum();
  CHECK(lhs == doctest::Approx(rhs).epsilon(1e-6));
}

TEST_CASE("symmetry search rejects a mesh that is not mirror-symmetric") {
  MatrixX3fR v = extract_mesh_arrays(make_template_sphere(16)).vertices;
  v(5, 0) -= 0.05f;  // vertex 5 has x < 0; its mirror image is no longer a vertex
  REQUIRE(v(5, 0) < 0);
  CHECK_THROWS_AS(find_mirror_symmetry(v), Error);
}
