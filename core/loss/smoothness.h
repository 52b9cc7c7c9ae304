#pragma once
// The smoothness (flatness) loss of ConvMesh (method-reference §5.5): face normals
// n_f = normalize((b − a) × (c − a)), and for every face's three edge-adjacent neighbours
//   L_flat = (F/2)·Σ_{k=1..3} mean_f (n_f · n_ff(f,k) − 1)²  =  Σ_{interior edges} (cos_e − 1)²,
// since each edge is seen once from each side. Off in inversion by default (weight 5e-5).
#include <Eigen/Core>
#include <utility>
#include <vector>

#include "geometry/mesh.h"
#include "geometry/mesh_arrays.h"

namespace meshinv::loss {

// F.normalize's ε for a zero-area face.
inline constexpr double kNormalEpsilon = 1e-12;

struct SmoothnessValue {
  double value = 0;
  MatrixX3fR gradient;  // #V by 3: d L_flat / d vertex positions
};

// Topology from OpenMesh, extracted once per template.
class Smoothness {
 public:
  // Throws meshinv::Error when `mesh` has a face that is not a triangle.
  explicit Smoothness(const Mesh& mesh);

  // L_flat of the vertex positions `vertices` (#V by 3, in the mesh's vertex order). Throws
  // meshinv::Error when the vertex count differs from the mesh's.
  SmoothnessValue evaluate(const MatrixX3fR& vertices) const;

  int face_count() const { return int(faces_.rows()); }
  const std::vector<std::pair<int, int>>& adjacent_faces() const { return adjacent_faces_; }

 private:
  int vertex_count_;
  MatrixX3iR faces_;
  std::vector<std::pair<int, int>> adjacent_faces_;  // the two faces of each interior edge
};

}  // namespace meshinv::loss
