#include "tests/geometry/postprocess/test_meshes.h"

#include <algorithm>
#include <random>
#include <vector>

#include "geometry/mesh_arrays.h"
#include "geometry/mesh_io.h"
#include "geometry/mesh_map_decoder.h"
#include "geometry/template_sphere.h"
#include "tests/test_support.h"

namespace meshinv::test {
namespace {

// Rebuilds `mesh` with each face's corners given by `corner_vertex(face, k)` over `points`.
template <typename CornerVertex>
Mesh rebuild(const Mesh& mesh, const std::vector<Mesh::Point>& points, bool reverse,
             CornerVertex corner_vertex) {
  Mesh out;
  for (const Mesh::Point& p : points) out.add_vertex(p);
  for (const Mesh::FaceHandle f : mesh.faces()) {
    std::vector<Mesh::VertexHandle> corners;
    std::vector<Mesh::TexCoord2D> uvs;
    int k = 0;
    for (const Mesh::HalfedgeHandle h : mesh.fh_range(f)) {
      corners.push_back(Mesh::VertexHandle(corner_vertex(f.idx(), k++, mesh.to_vertex_handle(h))));
      uvs.push_back(mesh.texcoord2D(h));
    }
    if (reverse) {
      std::reverse(corners.begin(), corners.end());
      std::reverse(uvs.begin(), uvs.end());
    }
    const Mesh::FaceHandle g = out.add_face(corners);
    for (const Mesh::HalfedgeHandle h : out.fh_range(g)) {
      for (size_t c = 0; c < corners.size(); ++c) {
        if (out.to_vertex_handle(h) == corners[c]) out.set_texcoord2D(h, uvs[c]);
      }
    }
  }
  out.update_normals();
  return out;
}

}  // namespace

Mesh deformed_template(int rings, unsigned seed, float amplitude) {
  Mesh mesh = make_template_sphere(rings);
  const MeshMapDecoder decoder(mesh, 32, 32);
  std::mt19937 rng(seed);
  PlanarMap map = random_map(3, 32, 32, rng);
  for (float& value : map.values) value *= amplitude;
  set_mesh_vertices(mesh, decoder.vertices(map));
  return mesh;
}

Mesh split_every_vertex(const Mesh& mesh) {
  std::vector<Mesh::Point> points;
  for (const Mesh::FaceHandle f : mesh.faces()) {
    for (const Mesh::HalfedgeHandle h : mesh.fh_range(f)) {
      points.push_back(mesh.point(mesh.to_vertex_handle(h)));
    }
  }
  return rebuild(mesh, points, false,
                 [](int face, int k, Mesh::VertexHandle) { return 3 * face + k; });
}

Mesh template_with_pole_pushed_through() {
  Mesh mesh = make_template_sphere(16);
  const Mesh::VertexHandle north(int(mesh.n_vertices()) - 1);
  mesh.set_point(north, Mesh::Point(0, -1.5f, 0));
  mesh.update_normals();
  return mesh;
}

Mesh reversed(const Mesh& mesh) {
  std::vector<Mesh::Point> points;
  for (const Mesh::VertexHandle v : mesh.vertices()) points.push_back(mesh.point(v));
  return rebuild(mesh, points, true, [](int, int, Mesh::VertexHandle v) { return v.idx(); });
}

Mesh chicken() { return read_mesh(data_path("real/chicken/chicken.obj")).mesh; }

}  // namespace meshinv::test
