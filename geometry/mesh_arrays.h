#pragma once
// Flat Eigen arrays extracted once from an OpenMesh mesh, for the hot loops (libigl shapes).
#include <Eigen/Core>

#include "geometry/mesh.h"

namespace meshinv {

using MatrixX3fR = Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor>;
using MatrixX2fR = Eigen::Matrix<float, Eigen::Dynamic, 2, Eigen::RowMajor>;
using MatrixX3iR = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;

struct MeshArrays {
  MatrixX3fR vertices;  // #V by 3 positions, in OpenMesh vertex order
  MatrixX3iR faces;     // #F by 3 vertex indices, in OpenMesh face order, CCW
  MatrixX2fR uvs;       // #UV by 2 distinct wedge UVs
  MatrixX3iR face_uvs;  // #F by 3 indices into uvs, corner k of face f ↔ faces(f, k)
};

// Requires halfedge texcoords on `mesh` (every meshinv template has them). Distinct UVs are
// bit-identical corner UVs, numbered in order of first use.
MeshArrays extract_mesh_arrays(const Mesh& mesh);

// Writes `vertices` (#V by 3) into the mesh's points; topology and UVs are unchanged, normals
// updated.
void set_mesh_vertices(Mesh& mesh, const MatrixX3fR& vertices);

}  // namespace meshinv
