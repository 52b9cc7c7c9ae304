#include "core/loss/smoothness.h"

#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <random>

#include "geometry/error.h"
#include "geometry/mesh_map_decoder.h"
#include "geometry/template_sphere.h"
#include "tests/support/finite_difference.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::loss;

namespace {

MatrixX3fR deformed_template(const Mesh& sphere, unsigned seed) {
  const MeshMapDecoder decoder(sphere, 32, 32);
  std::mt19937 rng(seed);
  std::normal_distribution<float> normal(0.0f, 0.1f);
  PlanarMap map(3, 32, 32);
  for (float& v : map.values) v = normal(rng);
  return decoder.vertices(map);
}

}  // namespace

TEST_CASE("smoothness: every face of the template has three neighbours") {
  const Smoothness loss(make_template_sphere(16));
  CHECK(loss.face_count() == 960);
  CHECK(loss.adjacent_faces().size() == 960 * 3 / 2);
  std::vector<int> neighbours(960, 0);
  for (const auto& [f, g] : loss.adjacent_faces()) ++neighbours[size_t(f)], ++neighbours[size_t(g)];
  for (const int n : neighbours) CHECK(n == 3);
}

TEST_CASE("smoothness: invariant under rotation and translation and zero for a flat fan") {
  const Mesh sphere = make_template_sphere(16);
  const MatrixX3fR vertices = deformed_template(sphere, 1);
  const Smoothness loss(sphere);
  const double value = loss.evaluate(vertices).value;
  CHECK(value > 0);
  const Eigen::Matrix3f rotation =
      Eigen::AngleAxisf(0.7f, Eigen::Vector3f(1, 2, -1).normalized()).toRotationMatrix();
  const MatrixX3fR moved =
      ((vertices * rotation.transpose()).rowwise() + Eigen::RowVector3f(0.3f, -0.2f, 0.5f)).eval();
  CHECK(loss.evaluate(moved).value == doctest::Approx(value).epsilon(1e-5));

  Mesh fan;
  std::vector<Mesh::VertexHandle> v;
  for (const auto& p : {Mesh::Point(0, 0, 0), Mesh::Point(1, 0, 0), Mesh::Point(0, 1, 0),
                        Mesh::Point(-1, 0, 0), Mesh::Point(0, -1, 0)}) {
    v.push_back(fan.add_vertex(p));
  }
  for (int k = 0; k < 4; ++k) fan.add_face(v[0], v[size_t(1 + k)], v[size_t(1 + (k + 1) % 4)]);
  MatrixX3fR flat(5, 3);
  flat << 0, 0, 0, 1, 0, 0, 0, 1, 0, -1, 0, 0, 0, -1, 0;
  const Smoothness fan_loss(fan);
  CHECK(fan_loss.adjacent_faces().size() == 4);
  CHECK(fan_loss.evaluate(flat).value == doctest::Approx(0.0));
  flat(0, 2) = 0.5f;  // a pyramid: each interior edge has (cos − 1)² > 0
  CHECK(fan_loss.evaluate(flat).value > 0);
  CHECK_THROWS_AS(fan_loss.evaluate(vertices), Error);
}

TEST_CASE("smoothness: gradient w.r.t. the vertices matches central differences") {
  const Mesh sphere = make_template_sphere(16);
  MatrixX3fR vertices = deformed_template(sphere, 2);
  const Smoothness loss(sphere);
  const MatrixX3fR gradient = loss.evaluate(vertices).gradient;
  auto value = [&] { return loss.evaluate(vertices).value; };
  // A small step: the faces at the poles are tiny, so the normals are strongly curved there.
  for (Eigen::Index i = 0; i < vertices.rows(); i += 5) {
    for (int k = 0; k < 3; ++k) {
      const double numeric = test::central_difference(vertices(i, k), 1.0f / 65536, value);
      CHECK(gradient(i, k) == doctest::Approx(numeric).epsilon(1e-3).scale(1e-3));
    }
  }
}
