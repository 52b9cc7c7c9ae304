#pragma once
// Arbitrary meshes come in any position and size; the renderer's cameras expect one about the
// origin within the unit ball (meshinv render --fit).
#include "geometry/mesh_arrays.h"

namespace meshinv {

// Moves the centre of the bounding box to the origin and scales the farthest vertex onto the
// unit sphere (a mesh whose vertices all coincide is only moved).
void fit_into_unit_ball(MatrixX3fR& vertices);

}  // namespace meshinv
