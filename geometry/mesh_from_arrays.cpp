#include "geometry/mesh_from_arrays.h"

#include <array>
#include <string>

#include "geometry/error.h"

namespace meshinv {

Mesh mesh_from_arrays(const MeshArrays& arrays) {
  if (arrays.face_uvs.rows() != arrays.faces.rows()) {
    throw Error("the mesh has " + std::to_string(arrays.faces.rows()) + " faces but UVs for " +
                std::to_string(arrays.face_uvs.rows()));
  }
  Mesh mesh;
  for (Eigen::Index v = 0; v < arrays.vertices.rows(); ++v) {
    mesh.add_vertex({arrays.vertices(v, 0), arrays.vertices(v, 1), arrays.vertices(v, 2)});
  }
  const auto checked = [](Eigen::Index f, const char* what, int index, Eigen::Index count) {
    if (index < 0 || index >= count) {
      throw Error("face " + std::to_string(f) + " names " + what + " " + std::to_string(index) +
                  " of " + std::to_string(count));
    }
    return index;
  };
  for (Eigen::Index f = 0; f < arrays.faces.rows(); ++f) {
    std::array<Mesh::VertexHandle, 3> corners;
    for (int k = 0; k < 3; ++k) {
      corners[size_t(k)] =
          mesh.vertex_handle(checked(f, "vertex", arrays.faces(f, k), arrays.vertices.rows()));
      checked(f, "UV", arrays.face_uvs(f, k), arrays.uvs.rows());
    }
    const Mesh::FaceHandle face = mesh.add_face(corners[0], corners[1], corners[2]);
    if (!face.is_valid()) {
      throw Error("face " + std::to_string(f) +
                  " makes the mesh non-manifold (clean it first: duplicate faces, non-manifold "
                  "edges or vertices)");
    }
    for (const Mesh::HalfedgeHandle h : mesh.fh_range(face)) {
      const Mesh::VertexHandle to = mesh.to_vertex_handle(h);
      for (int k = 0; k < 3; ++k) {
        if (corners[size_t(k)] != to) continue;
        const int uv = arrays.face_uvs(f, k);
        mesh.set_texcoord2D(h, {arrays.uvs(uv, 0), arrays.uvs(uv, 1)});
      }
    }
  }
  mesh.update_normals();
  return mesh;
}

}  // namespace meshinv
