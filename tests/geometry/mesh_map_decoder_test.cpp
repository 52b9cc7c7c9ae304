#include "geometry/mesh_map_decoder.h"

#include <doctest/doctest.h>

#include <random>

#include "geometry/npy.h"
#include "geometry/template_sphere.h"
#include "tests/test_support.h"

using namespace meshinv;

namespace {

// The oracle's pass threshold for vertices (oracle README: noise floor ~1e-6).
constexpr float kVertexTolerance = 5e-6f;

PlanarMap oracle_mesh_map(int sample) {
  const NpyArray<float> maps = read_npy_float32(test::data_path("oracle/expected_mesh_map.npy"));
  REQUIRE(maps.shape == std::vector<size_t>{3, 3, 32, 32});
  PlanarMap map(3, 32, 32);
  std::copy_n(maps.values.begin() + long(sample) * 3 * 32 * 32, 3 * 32 * 32, map.values.data());
  return map;
}

MatrixX3fR oracle_vertices(int sample) {
  const NpyArray<float> v = read_npy_float32(test::data_path("oracle/expected_vertices.npy"));
  REQUIRE(v.shape == std::vector<size_t>{3, 482, 3});
  return Eigen::Map<const MatrixX3fR>(v.values.data() + long(sample) * 482 * 3, 482, 3);
}

}  // namespace

TEST_CASE("mesh map decoder reproduces the official vertices on the official template") {
  const MeshMapDecoder decoder(test::read_official_template(16), 32, 32);
  for (int sample = 0; sample < 3; ++sample) {
    const MatrixX3fR ours = decoder.vertices(oracle_mesh_map(sample));
    const float error = (ours - oracle_vertices(sample)).cwiseAbs().maxCoeff();
    MESSAGE("sample " << sample << ": max |Δvertex| = " << error);
    CHECK(error < kVertexTolerance);
  }
}

TEST_CASE("mesh map decoder reproduces the official vertices on our own template") {
  const MeshMapDecoder decoder(make_template_sphere(16), 32, 32);
  const MatrixX3fR official_template =
      extract_mesh_arrays(test::read_official_template(16)).vertices;
  const std::vector<int> to_ours =
      test::match_rows(official_template, decoder.template_vertices(), 2e-6f);
  for (int sample = 0; sample < 3; ++sample) {
    const MatrixX3fR ours = decoder.vertices(oracle_mesh_map(sample));
    const MatrixX3fR expected = oracle_vertices(sample);
    float error = 0;
    for (int i = 0; i < 482; ++i) {
      REQUIRE(to_ours[size_t(i)] >= 0);
      error =
          std::max(error, (ours.row(to_ours[size_t(i)]) - expected.row(i)).cwiseAbs().maxCoeff());
    }
    MESSAGE("sample " << sample << ": max |Δvertex| = " << error);
    CHECK(error < kVertexTolerance);
  }
}

TEST_CASE("mesh map decoder adjoint passes the finite-difference check") {
  const MeshMapDecoder decoder(make_template_sphere(16), 32, 32);
  std::mt19937 rng(11);
  const PlanarMap map = test::random_map(3, 32, 32, rng);
  MatrixX3fR upstream(482, 3);
  std::normal_distribution<float> normal;
  for (float& x : upstream.reshaped()) x = normal(rng);
  const PlanarMap gradient = decoder.vertices_adjoint(upstream);
  // L(map) = ⟨vertices(map), upstream⟩; central differences on a random subset of map entries.
  auto loss = [&](const PlanarMap& m) {
    return (decoder.vertices(m).cast<double>().array() * upstream.cast<double>().array()).sum();
  };
  std::uniform_int_distribution<Eigen::Index> pick(0, map.values.size() - 1);
  for (int trial = 0; trial < 60; ++trial) {
    const Eigen::Index i = pick(rng);
    PlanarMap plus = map, minus = map;
    const float h = 1e-2f;
    plus.values[i] += h;
    minus.values[i] -= h;
    const double numeric = (loss(plus) - loss(minus)) / (2 * h);
    CHECK(gradient.values[i] == doctest::Approx(numeric).epsilon(1e-3).scale(1e-3));
  }
}
