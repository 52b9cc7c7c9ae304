#include "geometry/half_mesh_map_decoder.h"

#include <doctest/doctest.h>

#include <random>

#include "geometry/error.h"
#include "geometry/half_map.h"
#include "geometry/template_sphere.h"

using namespace meshinv;

TEST_CASE("half mesh map decoder is the generator's adjust_poles then symmetrize then decode") {
  const Mesh sphere = make_template_sphere(31);
  const HalfMeshMapDecoder decoder(sphere, 32);
  std::mt19937 rng(1);
  std::normal_distribution<float> normal(0.0f, 0.1f);
  PlanarMap half(3, 32, 16);
  for (float& v : half.values) v = normal(rng);
  PlanarMap full;
  const MatrixX3fR vertices = decoder.vertices(half, &full);

  PlanarMap adjusted = half;
  adjust_poles(adjusted);
  const PlanarMap expected_full = symmetrize_half_map(adjusted);
  CHECK(full.values == expected_full.values);
  const MeshMapDecoder full_decoder(sphere, 32, 32);
  CHECK(vertices == full_decoder.vertices(expected_full));
  // Mirror-symmetric by construction (method-reference §1.3).
  const MirrorSymmetry& symmetry = full_decoder.symmetry();
  for (size_t i = 0; i < symmetry.negative.size(); ++i) {
    const Eigen::RowVector3f a = vertices.row(symmetry.negative[i]);
    const Eigen::RowVector3f b = vertices.row(symmetry.positive[i]);
    CHECK(a.x() == doctest::Approx(-b.x()).epsilon(1e-5));
    CHECK(a.y() == doctest::Approx(b.y()).epsilon(1e-5));
  }
  CHECK_THROWS_AS(decoder.vertices(PlanarMap(3, 32, 32)), Error);
}

TEST_CASE("half mesh map decoder adjoint is the transpose of its linear map") {
  // vertices(m) = template + J·m, so ⟨J·d, g⟩ must equal ⟨d, Jᵀ·g⟩ for any d and g.
  const Mesh sphere = make_template_sphere(16);
  const HalfMeshMapDecoder decoder(sphere, 32);
  std::mt19937 rng(2);
  std::normal_distribution<float> normal;
  PlanarMap direction(3, 32, 16);
  for (float& v : direction.values) v = normal(rng);
  MatrixX3fR vertex_gradient(decoder.template_vertices().rows(), 3);
  for (Eigen::Index i = 0; i < vertex_gradient.size(); ++i) vertex_gradient.data()[i] = normal(rng);
  const MatrixX3fR moved = decoder.vertices(direction) - decoder.template_vertices();
  const double forward =
      (moved.cast<double>().array() * vertex_gradient.cast<double>().array()).sum();
  const PlanarMap adjoint = decoder.vertices_adjoint(vertex_gradient);
  const double backward = adjoint.values.cast<double>().dot(direction.values.cast<double>());
  CHECK(backward == doctest::Approx(forward).epsilon(1e-4));
}
