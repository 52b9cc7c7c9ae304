#pragma once
// Reflectional symmetry of the template about x = 0 (method-reference §1.3).
#include <vector>

#include "geometry/mesh_arrays.h"

namespace meshinv {

// |x| below this is "on the symmetry plane" (method-reference §1.3).
inline constexpr float kSymmetryPlaneTolerance = 1e-4f;

struct MirrorSymmetry {
  std::vector<int> negative;  // vertices with x < −tolerance, in vertex order
  std::vector<int> zero;      // vertices with |x| ≤ tolerance, in vertex order
  std::vector<int> positive;  // positive[i] = the vertex nearest to the mirror image of negative[i]
  int vertex_count = 0;

  // The independent vertices in the reference's order: positive, then zero (257 for 16 rings).
  std::vector<int> independent() const;
};

// Finds the split of `vertices` (#V by 3). Throws meshinv::Error if some negative vertex has no
// mirror partner within 1e-3 (the mesh is not mirror-symmetric).
MirrorSymmetry find_mirror_symmetry(const MatrixX3fR& vertices,
                                    float tolerance = kSymmetryPlaneTolerance);

// Full displacement field (#V by 3) from the displacements of the independent vertices
// (#independent by 3, in `independent()` order): delta[neg] = delta[pos]·(−1, 1, 1), delta[zero].x
// = 0.
MatrixX3fR symmetrize_displacements(const MirrorSymmetry& symmetry,
                                    const MatrixX3fR& independent_displacements);

// Adjoint of symmetrize_displacements: gradient w.r.t. the independent displacements.
MatrixX3fR symmetrize_displacements_adjoint(const MirrorSymmetry& symmetry,
                                            const MatrixX3fR& displacement_gradient);

}  // namespace meshinv
