#pragma once
// Folds at the mirror plane of a mirror-symmetric shape (MirrorSymmetry, method-reference §1.3).
// The symmetric decoding moves a vertex of the x > 0 half and its mirror image together; when the
// displacement carries a vertex next to the plane across it, its image crosses the other way, the
// two swap sides and the faces between them overlap. On the cars model this happens in the ring
// next to a pole (its vertices lie ~0.01 from the plane): 7 self-intersecting face pairs, the
// count the reconstructions of real car photos showed. Putting each crossed pair back on its own
// side (x → −x for both) leaves the set of points and the mirror symmetry as they were and
// unfolds the surface; the UVs stay with their vertices.
#include "geometry/mesh_arrays.h"
#include "geometry/symmetry.h"

namespace meshinv {

// Negates x of every mirror pair (positive[i], negative[i]) whose positive vertex has x < 0,
// in `vertices` (#V by 3, in the symmetry's vertex order). Returns the number of pairs changed.
// Throws meshinv::Error when the vertex count differs from the symmetry's.
int unfold_mirror_plane(const MirrorSymmetry& symmetry, MatrixX3fR& vertices);

}  // namespace meshinv
