#pragma once
// Small closed and open test surfaces for the metric tests.
#include "geometry/mesh_arrays.h"

namespace meshinv::test {

// The unit cube [0, 1]³, 12 outward CCW triangles (no UVs).
MeshArrays unit_cube();

}  // namespace meshinv::test
