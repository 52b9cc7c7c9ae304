#pragma once
// The generator's mesh path from its half mesh map to vertex positions (method-reference §1.5,
// §1.7): half map C × H × W/2 → adjust_poles → symmetrize → full map C × H × W → MeshMapDecoder,
// so that every shape it produces is mirror-symmetric and exactly what a generator could output.
// Shared by the pseudo-GT mesh fit and the no-prior baseline, which optimise the half map itself.
#include "geometry/mesh.h"
#include "geometry/mesh_map_decoder.h"
#include "geometry/planar_map.h"

namespace meshinv {

class HalfMeshMapDecoder {
 public:
  // `mesh_map_size`: the full map's side (32 for ConvMesh); the half map is size × size/2.
  HalfMeshMapDecoder(const Mesh& template_mesh, int mesh_map_size);

  // #V by 3 vertex positions of a 3 × size × size/2 half map; `full_map`, when given, receives
  // the 3 × size × size full map (what GeneratorOutput::mesh_map holds for one sample).
  MatrixX3fR vertices(const PlanarMap& half_map, PlanarMap* full_map = nullptr) const;
  // Gradient w.r.t. the half map (3 × size × size/2) for a vertex-position gradient (#V by 3).
  PlanarMap vertices_adjoint(const MatrixX3fR& vertex_gradient) const;

  int size() const { return size_; }
  const MatrixX3fR& template_vertices() const { return decoder_.template_vertices(); }

 private:
  int size_;
  MeshMapDecoder decoder_;
};

}  // namespace meshinv
