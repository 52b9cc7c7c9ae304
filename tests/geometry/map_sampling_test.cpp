#include "geometry/map_sampling.h"

#include <doctest/doctest.h>

#include <random>

#include "geometry/error.h"
#include "geometry/half_map.h"
#include "geometry/template_sphere.h"
#include "tests/test_support.h"

using namespace meshinv;

namespace {

double dot(const PlanarMap& a, const PlanarMap& b) {
  return a.values.cast<double>().dot(b.values.cast<double>());
}

}  // namespace

TEST_CASE("bilinear sampling hits texel centres in u and texel rows at corner-aligned v") {
  std::mt19937 rng(1);
  const PlanarMap map = test::random_map(3, 8, 16, rng);
  float out[3];
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 16; ++x) {
      const float u = (float(x) + 0.5f) / 16.0f, v = 1.0f - float(y) / 7.0f;
      sample_bilinear(map, bilinear_tap(u, v, 16, 8), out);
      for (int c = 0; c < 3; ++c) CHECK(out[c] == doctest::Approx(map.at(c, y, x)).epsilon(1e-6));
    }
  }
}

TEST_CASE("bilinear sampling wraps around in u") {
  std::mt19937 rng(2);
  const PlanarMap map = test::random_map(1, 4, 8, rng);
  float at_seam, expected;
  // u = 0 lies halfway between the last and the first column.
  sample_bilinear(map, bilinear_tap(0.0f, 1.0f, 8, 4), &at_seam);
  expected = 0.5f * (map.at(0, 0, 7) + map.at(0, 0, 0));
  CHECK(at_seam == doctest::Approx(expected).epsilon(1e-6));
  float a, b;
  sample_bilinear(map, bilinear_tap(0.01f, 0.3f, 8, 4), &a);
  sample_bilinear(map, bilinear_tap(1.01f, 0.3f, 8, 4), &b);
  CHECK(a == doctest::Approx(b).epsilon(1e-5));
}

TEST_CASE("bilinear map adjoint and uv derivatives pass finite-difference checks") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  const PlanarMap map = test::random_map(3, 32, 32, rng);
  for (int trial = 0; trial < 50; ++trial) {
    const float u = uniform(rng), v = 0.02f + 0.96f * uniform(rng);
    const BilinearTap tap = bilinear_tap(u, v, 32, 32);
    const float g[3] = {0.3f, -1.2f, 0.7f};
    PlanarMap gradient(3, 32, 32);
    sample_bilinear_adjoint(gradient, tap, g);
    float out[3], with_derivatives[3], d_du[3], d_dv[3];
    sample_bilinear(map, tap, out);
    sample_bilinear_with_derivatives(map, tap, with_derivatives, d_du, d_dv);
    for (int c = 0; c < 3; ++c) CHECK(with_derivatives[c] == out[c]);
    // Map adjoint: ⟨sample(map), g⟩ is linear in the map, so its gradient is exact.
    CHECK(dot(gradient, map) ==
          doctest::Approx(out[0] * g[0] + out[1] * g[1] + out[2] * g[2]).epsilon(1e-5));
    // uv derivatives of each channel, by central differences inside one texel cell.
    auto channel = [&](int c, float uu, float vv) {
      float o[3];
      sample_bilinear(map, bilinear_tap(uu, vv, 32, 32), o);
      return double(o[c]);
    };
    const float h = 1e-4f;
    const bool same_column = bilinear_tap(u + h, v, 32, 32).x0 == tap.x0 &&
                             bilinear_tap(u - h, v, 32, 32).x0 == tap.x0;
    const bool same_row = bilinear_tap(u, v + h, 32, 32).y0 == tap.y0 &&
                          bilinear_tap(u, v - h, 32, 32).y0 == tap.y0;
    for (int c = 0; c < 3; ++c) {
      if (same_column) {
        const double fd = (channel(c, u + h, v) - channel(c, u - h, v)) / (2 * h);
        CHECK(d_du[c] == doctest::Approx(fd).epsilon(2e-2));
      }
      if (same_row) {
        const double fd = (channel(c, u, v + h) - channel(c, u, v - h)) / (2 * h);
        CHECK(d_dv[c] == doctest::Approx(fd).epsilon(2e-2));
      }
    }
  }
}

TEST_CASE("topology UVs put seam vertices at u = 0 and poles at u = 0.5") {
  const Mesh mesh = make_template_sphere(16);
  const MatrixX2fR uv = topology_uvs(mesh);
  const MeshArrays m = extract_mesh_arrays(mesh);
  int seam = 0;
  for (int i = 0; i < uv.rows(); ++i) {
    const auto p = m.vertices.row(i);
    if (std::abs(p(1)) == 1.0f) {
      CHECK(uv(i, 0) == doctest::Approx(0.5f).epsilon(1e-6));
      CHECK(uv(i, 1) == (p(1) > 0 ? 1.0f : 0.0f));
    } else if (p(2) == 0.0f && p(0) < 0) {
      ++seam;
      CHECK(uv(i, 0) == 0.0f);
    }
  }
  CHECK(seam == 15);
}

TEST_CASE("point sampler adjoint is the transpose of sampling") {
  std::mt19937 rng(4);
  const Mesh mesh = make_template_sphere(16);
  const PointSampler sampler(topology_uvs(mesh), 32, 32);
  const PlanarMap map = test::random_map(3, 32, 32, rng);
  const Eigen::MatrixXf samples = sampler.sample(map);
  const Eigen::MatrixXf upstream = Eigen::MatrixXf::Random(samples.rows(), 3);
  const PlanarMap adjoint = sampler.sample_adjoint(upstream);
  CHECK(dot(adjoint, map) ==
        doctest::Approx((samples.cast<double>().array() * upstream.cast<double>().array()).sum())
            .epsilon(1e-5));
  CHECK_THROWS_AS(sampler.sample(PlanarMap(3, 16, 32)), Error);
}

TEST_CASE("symmetrize_half_map mirrors about the u = 0.25 and u = 0.75 lines") {
  PlanarMap half(1, 2, 16);
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 16; ++x) half.at(0, y, x) = float(x);
  }
  const PlanarMap full = symmetrize_half_map(half);
  const std::vector<float> expected = {7, 6, 5,  4,  3,  2,  1,  0,  0,  1,  2,  3,  4,  5,  6, 7,
                                       8, 9, 10, 11, 12, 13, 14, 15, 15, 14, 13, 12, 11, 10, 9, 8};
  REQUIRE(full.width == 32);
  for (int x = 0; x < 32; ++x) CHECK(full.at(0, 1, x) == expected[size_t(x)]);
  // Column j equals column (N − 1 − j) mod 2N (the property the oracle data has).
  for (int x = 0; x < 32; ++x) CHECK(full.at(0, 0, x) == full.at(0, 0, (15 - x + 32) % 32));
  CHECK_THROWS_AS(symmetrize_half_map(PlanarMap(1, 2, 7)), Error);
}

TEST_CASE("symmetrize_half_map and adjust_poles adjoints are exact") {
  std::mt19937 rng(5);
  const PlanarMap half = test::random_map(3, 32, 16, rng);
  const PlanarMap upstream_full = test::random_map(3, 32, 32, rng);
  CHECK(dot(symmetrize_half_map(half), upstream_full) ==
        doctest::Approx(dot(half, symmetrize_half_map_adjoint(upstream_full))).epsilon(1e-5));

  PlanarMap adjusted = half;
  adjust_poles(adjusted);
  for (int c = 0; c < 3; ++c) {
    for (int x = 1; x < 16; ++x) {
      CHECK(adjusted.at(c, 0, x) == adjusted.at(c, 0, 0));
      CHECK(adjusted.at(c, 31, x) == adjusted.at(c, 31, 0));
      CHECK(adjusted.at(c, 10, x) == half.at(c, 10, x));
    }
  }
  PlanarMap upstream_half = test::random_map(3, 32, 16, rng);
  const double lhs = dot(adjusted, upstream_half);
  adjust_poles_adjoint(upstream_half);
  CHECK(lhs == doctest::Approx(dot(half, upstream_half)).epsilon(1e-5));
}
