#include "geometry/mesh_arrays.h"

#include <map>
#include <utility>

#include "geometry/error.h"

namespace meshinv {

MeshArrays extract_mesh_arrays(const Mesh& mesh) {
  if (!mesh.has_halfedge_texcoords2D()) throw Error("mesh has no per-corner UVs");
  MeshArrays arrays;
  arrays.vertices.resize(Eigen::Index(mesh.n_vertices()), 3);
  for (const Mesh::VertexHandle v : mesh.vertices()) {
    const Mesh::Point& p = mesh.point(v);
    arrays.vertices.row(v.idx()) << p[0], p[1], p[2];
  }
  arrays.faces.resize(Eigen::Index(mesh.n_faces()), 3);
  arrays.face_uvs.resize(Eigen::Index(mesh.n_faces()), 3);
  std::map<std::pair<float, float>, int> uv_index;
  std::vector<std::pair<float, float>> distinct;
  for (const Mesh::FaceHandle f : mesh.faces()) {
    int corner = 0;
    for (const Mesh::HalfedgeHandle h : mesh.fh_range(f)) {
      if (corner == 3) throw Error("mesh has a face with more than 3 corners");
      const Mesh::TexCoord2D& t = mesh.texcoord2D(h);
      const auto key = std::make_pair(t[0], t[1]);
      const auto [it, inserted] = uv_index.emplace(key, int(distinct.size()));
      if (inserted) distinct.push_back(key);
      arrays.faces(f.idx(), corner) = mesh.to_vertex_handle(h).idx();
      arrays.face_uvs(f.idx(), corner) = it->second;
      ++corner;
    }
  }
  arrays.uvs.resize(Eigen::Index(distinct.size()), 2);
  for (size_t i = 0; i < distinct.size(); ++i) {
    arrays.uvs.row(Eigen::Index(i)) << distinct[i].first, distinct[i].second;
  }
  return arrays;
}

void set_mesh_vertices(Mesh& mesh, const MatrixX3fR& vertices) {
  if (vertices.rows() != Eigen::Index(mesh.n_vertices())) {
    throw Error("vertex array has " + std::to_string(vertices.rows()) + " rows for a mesh of " +
                std::to_string(mesh.n_vertices()) + " vertices");
  }
  for (const Mesh::VertexHandle v : mesh.vertices()) {
    mesh.set_point(v,
                   Mesh::Point(vertices(v.idx(), 0), vertices(v.idx(), 1), vertices(v.idx(), 2)));
  }
  mesh.update_normals();
}

}  // namespace meshinv
