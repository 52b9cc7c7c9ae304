#include "plugin/facade_mesh.h"

#include <filesystem>

#include "geometry/error.h"

namespace meshinv::facade {

TexturedMesh textured_mesh(const Mesh& mesh, const std::string& texture_path) {
  const MeshArrays arrays = extract_mesh_arrays(mesh);
  TexturedMesh out;
  out.vertices.assign(arrays.vertices.data(), arrays.vertices.data() + arrays.vertices.size());
  out.faces.assign(arrays.faces.data(), arrays.faces.data() + arrays.faces.size());
  out.wedge_uvs.reserve(size_t(arrays.face_uvs.size()) * 2);
  for (Eigen::Index f = 0; f < arrays.face_uvs.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      out.wedge_uvs.push_back(arrays.uvs(arrays.face_uvs(f, k), 0));
      out.wedge_uvs.push_back(arrays.uvs(arrays.face_uvs(f, k), 1));
    }
  }
  out.texture_path = std::filesystem::absolute(texture_path).lexically_normal().string();
  return out;
}

MeshArrays mesh_arrays(const TexturedMesh& in) {
  if (in.vertices.size() % 3 != 0 || in.faces.size() % 3 != 0 ||
      in.wedge_uvs.size() != in.faces.size() * 2) {
    throw Error("the mesh arrays disagree in size (3 per vertex, 3 per face, 6 UVs per face)");
  }
  if (in.faces.empty()) throw Error("the mesh has no faces");
  MeshArrays arrays;
  const Eigen::Index faces = Eigen::Index(in.faces.size() / 3);
  arrays.vertices =
      Eigen::Map<const MatrixX3fR>(in.vertices.data(), Eigen::Index(in.vertices.size() / 3), 3);
  arrays.faces = Eigen::Map<const MatrixX3iR>(in.faces.data(), faces, 3);
  arrays.uvs = Eigen::Map<const MatrixX2fR>(in.wedge_uvs.data(), 3 * faces, 2);
  arrays.face_uvs.resize(faces, 3);
  for (Eigen::Index corner = 0; corner < 3 * faces; ++corner) {
    arrays.face_uvs(corner / 3, corner % 3) = int(corner);
  }
  return arrays;
}

}  // namespace meshinv::facade
