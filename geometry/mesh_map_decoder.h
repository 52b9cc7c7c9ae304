#pragma once
// From a full mesh (displacement) map to vertex positions, as the reference does it
// (method-reference §1.5): sample the map at the topology UVs of the independent vertices, turn
// the coefficients into displacements in the local frames, symmetrise, add to the template.
// Building the decoder precomputes everything that depends on the template only.
#include <vector>

#include "geometry/local_frames.h"
#include "geometry/map_sampling.h"
#include "geometry/mesh.h"
#include "geometry/symmetry.h"

namespace meshinv {

class MeshMapDecoder {
 public:
  // `mesh_map_width` × `mesh_map_height`: the full map size (32 × 32 for ConvMesh).
  MeshMapDecoder(const Mesh& template_mesh, int mesh_map_width, int mesh_map_height);

  // #V by 3 vertex positions for a 3 × H × W full mesh map.
  MatrixX3fR vertices(const PlanarMap& mesh_map) const;
  // Gradient w.r.t. the mesh map for a vertex-position gradient (#V by 3).
  PlanarMap vertices_adjoint(const MatrixX3fR& vertex_gradient) const;

  const MatrixX3fR& template_vertices() const { return template_vertices_; }
  const MirrorSymmetry& symmetry() const { return symmetry_; }

 private:
  MatrixX3fR template_vertices_;
  MirrorSymmetry symmetry_;
  std::vector<int> independent_;
  LocalFrames frames_;
  PointSampler sampler_;
};

}  // namespace meshinv
