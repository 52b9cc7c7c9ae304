#pragma once
// Which cells of a grid lie inside a surface that need not be closed: along every grid line
// through cell centres parallel to x, to y and to z, the crossings with the triangles are counted
// (a centre with an odd number of crossings on one side is inside by that axis), and a cell is
// inside when at least 2 of the 3 axes say so. On a closed surface this is the ordinary parity
// test three times. On an open one (a car body with open wheel arches, a shell without a bottom)
// the lines that pass through a hole give wrong answers along that axis only, and the vote of the
// other two axes usually corrects them: an approximation, reported as such by its callers.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "geometry/mesh_arrays.h"

namespace meshinv::metrics {

// Occupancy of the N³ cells with centres low + (i + ½, j + ½, k + ½)·step, at index
// (i·N + j)·N + k; 1 inside, 0 outside. Faces of `faces` (#F by 3) of `vertices` (#V by 3) are
// used as a triangle soup (orientation and connectivity do not matter).
std::vector<std::uint8_t> parity_vote_occupancy(const MatrixX3fR& vertices, const MatrixX3iR& faces,
                                                const Eigen::Vector3d& low,
                                                const Eigen::Vector3d& step, int resolution);

}  // namespace meshinv::metrics
