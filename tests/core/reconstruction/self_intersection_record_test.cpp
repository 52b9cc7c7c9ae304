// The fold of the bundled prior's meshes at the mirror plane (geometry/mirror_fold.h) on a real
// shape that has it, its repair, and what report.json then says (self_intersection_record.h).
#include "core/reconstruction/self_intersection_record.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <array>

#include "core/prior/generator_file.h"
#include "core/reconstruction/default_model.h"
#include "geometry/error.h"
#include "geometry/mesh_arrays.h"
#include "geometry/mesh_map_decoder.h"
#include "geometry/mirror_fold.h"
#include "geometry/postprocess/mesh_checks.h"
#include "geometry/symmetry.h"
#include "geometry/template_sphere.h"

using namespace meshinv;
using namespace meshinv::reconstruction;

namespace {

// The z that `meshinv evaluate` found with the bundled prior for the val picture
// assimp-jeep1_0005 (data/prior/cars, main at 1a9ef93): its mesh carried the 7 pairs.
constexpr std::array<float, 32> kFoldedZ = {
    0.576155841f,  -0.0193918999f, 0.211600706f,  -0.217884883f, -0.292672575f, -0.667514205f,
    0.364758074f,  -0.130001992f,  0.22038734f,   -0.337612629f, -0.244559377f, -0.239347368f,
    -0.995423198f, -0.560354233f,  0.483617395f,  0.683861494f,  0.0204570014f, 0.518409252f,
    0.264201999f,  0.665114462f,   -0.276922584f, 0.368986815f,  -1.33826935f,  -0.643882573f,
    0.125762492f,  0.0112826163f,  -0.314986974f, -0.37150377f,  -0.312262982f, -0.264609545f,
    0.44882369f,   -0.271360248f};

struct Decoded {
  Mesh template_mesh;
  MatrixX3fR vertices;
};

Decoded decode_folded_shape() {
  const std::unique_ptr<prior::Generator> generator = prior::load_generator(default_model_path());
  generator->set_training(false);
  const prior::GeneratorConfig& config = generator->config();
  REQUIRE(config.latent_dim == int(kFoldedZ.size()));
  nn::Tensor z(1, config.latent_dim);
  std::copy(kFoldedZ.begin(), kFoldedZ.end(), z.data());
  const nn::Tensor& map = generator->forward(z, {}).mesh_map;
  PlanarMap mesh_map(map.c(), map.h(), map.w());
  std::copy_n(map.data(), mesh_map.values.size(), mesh_map.values.data());
  Decoded decoded{make_template_sphere(config.template_rings), {}};
  const MeshMapDecoder decoder(decoded.template_mesh, config.mesh_resolution,
                               config.mesh_resolution);
  decoded.vertices = decoder.vertices(mesh_map);
  return decoded;
}

int self_intersections(const Mesh& template_mesh, const MatrixX3fR& vertices) {
  Mesh mesh = template_mesh;
  set_mesh_vertices(mesh, vertices);
  return postprocess::check_mesh(mesh).self_intersections;
}

}  // namespace

TEST_CASE("the prior's fold at the mirror plane: 7 face pairs at a pole, unfolded to none") {
  const Decoded decoded = decode_folded_shape();
  const MirrorSymmetry symmetry =
      find_mirror_symmetry(extract_mesh_arrays(decoded.template_mesh).vertices);
  CHECK(self_intersections(decoded.template_mesh, decoded.vertices) == 7);

  MatrixX3fR unfolded = decoded.vertices;
  const int pairs = unfold_mirror_plane(symmetry, unfolded);
  MESSAGE(pairs << " mirror pairs had crossed the plane");
  CHECK(pairs >= 1);
  CHECK(self_intersections(decoded.template_mesh, unfolded) == 0);
  // The points are the same set (each crossed pair swapped its two mirror-image points) and
  // no vertex of the x > 0 half is left on the other side.
  for (size_t i = 0; i < symmetry.positive.size(); ++i) {
    const int p = symmetry.positive[i], n = symmetry.negative[i];
    CHECK(unfolded(p, 0) >= 0);
    const bool swapped = unfolded(p, 0) != decoded.vertices(p, 0);
    CHECK(unfolded.row(p) == (swapped ? decoded.vertices.row(n) : decoded.vertices.row(p)));
  }
  CHECK(unfold_mirror_plane(symmetry, unfolded) == 0);  // nothing left to unfold

  // What report.json says about such a shape once repaired.
  inversion::InversionResult result;
  result.vertices = unfolded;
  result.unfolded_vertices_before = decoded.vertices;
  result.unfolded_mirror_pairs = pairs;
  Mesh written = decoded.template_mesh;
  set_mesh_vertices(written, unfolded);
  const postprocess::PostprocessReport checks = postprocess::postprocess(written, {});
  const SelfIntersectionRecord record =
      self_intersection_record(decoded.template_mesh, result, checks);
  CHECK_FALSE(record.before_refinement.has_value());
  CHECK(record.decoded == 7);
  CHECK(record.remaining == 0);
  CHECK(record.status() == "repaired");
}

TEST_CASE("self-intersection status: none found, removed by refinement, repaired, remaining") {
  SelfIntersectionRecord record;
  CHECK(record.status() == "none found");
  record.before_refinement = 7;
  CHECK(record.status() == "removed by refinement");
  record.decoded = 7;
  record.unfolded_mirror_pairs = 1;
  CHECK(record.status() == "repaired");
  record.remaining = 3;
  CHECK(record.status() == "remaining 3");
}

TEST_CASE("unfolding checks the shape's vertex count") {
  const Mesh sphere = make_template_sphere(16);
  const MirrorSymmetry symmetry = find_mirror_symmetry(extract_mesh_arrays(sphere).vertices);
  MatrixX3fR too_few = MatrixX3fR::Zero(10, 3);
  CHECK_THROWS_AS(unfold_mirror_plane(symmetry, too_few), Error);
}
