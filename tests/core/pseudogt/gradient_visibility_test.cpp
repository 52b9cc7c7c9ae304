#include "core/pseudogt/gradient_visibility.h"

#include <doctest/doctest.h>

#include "core/pseudogt/visibility_agreement.h"
#include "geometry/image_io.h"
#include "geometry/mesh_io.h"
#include "geometry/mesh_map_decoder.h"
#include "geometry/npy.h"
#include "geometry/template_sphere.h"
#include "geometry/texture_projection.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::pseudogt;

TEST_CASE("resize_bilinear is interpolate(bilinear, align_corners=False)") {
  // 4 → 2 samples at source 0.5 and 2.5: means of neighbouring pairs; 2 → 4 at −0.25 (clamped
  // to 0), 0.25, 0.75, 1.25 (clamped to the last texel).
  const std::vector<float> row{0, 2, 4, 8};
  CHECK(resize_bilinear(row, 4, 1, 2, 1) == std::vector<float>{1, 6});
  const std::vector<float> pair{0, 4};
  CHECK(resize_bilinear(pair, 2, 1, 4, 1) == std::vector<float>{0, 1, 3, 4});
  CHECK(resize_bilinear(row, 2, 2, 2, 2) == row);
}

namespace {

WeakPerspectiveCamera<float> camera() {
  WeakPerspectiveCamera<float> c;
  c.scale = 0.7f;
  c.tx = 0.05f;
  c.ty = -0.03f;
  c.quaternion = Eigen::Vector4f(0.6124f, 0.3536f, -0.6124f, 0.3536f);
  return c;
}

}  // namespace

TEST_CASE(
    "Embree and gradient visibility agree on the template, a deformed template and a real mesh") {
  constexpr int kTexture = 128;
  const Mesh sphere = make_template_sphere(16);
  std::vector<std::pair<std::string, Mesh>> meshes;
  meshes.emplace_back("template", sphere);
  Mesh deformed = sphere;
  {
    const MeshMapDecoder decoder(sphere, 32, 32);
    const NpyArray<float> maps = read_npy_float32(test::data_path("oracle/expected_mesh_map.npy"));
    PlanarMap map(3, 32, 32);
    std::copy_n(maps.values.begin(), 3 * 32 * 32, map.values.data());
    set_mesh_vertices(deformed, decoder.vertices(map));
  }
  meshes.emplace_back("deformed template", deformed);
  Mesh chicken = read_mesh(test::data_path("real/chicken/chicken.obj")).mesh;
  {
    MeshArrays a = extract_mesh_arrays(chicken);
    a.vertices.rowwise() -= a.vertices.colwise().mean();
    a.vertices /= a.vertices.rowwise().norm().maxCoeff();
    set_mesh_vertices(chicken, a.vertices);
  }
  meshes.emplace_back("chicken", chicken);

  for (const auto& [name, mesh] : meshes) {
    TextureProjectionOptions options;
    options.width = options.height = kTexture;
    options.rows = TexelRows::corner_aligned;  // the renderer's texel grid
    TextureProjector projector(mesh, options);
    // Everything foreground: the Embree verdict alone.
    Image photo(256, 256, 3), mask(256, 256, 1);
    std::fill(mask.pixels.begin(), mask.pixels.end(), 1.0f);
    const ProjectedTexture embree =
        projector.project(projector.mesh().vertices, camera(), photo, mask);
    const MatrixX3fR ndc = project(camera(), projector.mesh().vertices);
    GradientVisibilityOptions g;
    g.render_size = 1024;
    const std::vector<unsigned char> gradient =
        gradient_visibility(ndc, projector.mesh(), kTexture, kTexture, g);
    const VisibilityAgreement a =
        compare_visibility(embree.visible, gradient, projector.atlas(), projector.mesh(), ndc);
    MESSAGE(name, ": ", a.summary());
    CHECK(a.covered == projector.atlas().covered_texels);
    CHECK(a.both > 0.2 * a.covered);
    CHECK(a.agreement() > 0.9);
    // Where they differ it is mostly the bilinear footprint, then the silhouette.
    CHECK(a.agreement_beyond_footprint() > 0.97);
    CHECK(a.other < 0.02 * a.covered);
    CHECK(a.embree_only < 0.005 * a.covered);
  }
}
