#pragma once
// Uniform random points on a triangle surface: a face is drawn with probability proportional to
// its area, then a point uniformly inside it (the square-root barycentric map). Seeded: the same
// mesh, count and seed give the same points.
#include <cstdint>

#include "geometry/mesh_arrays.h"

namespace meshinv::metrics {

// `count` points (count by 3) on the faces `faces` (#F by 3) of `vertices` (#V by 3). Throws
// meshinv::Error when the surface has zero (or non-finite) total area or `count` < 1.
Eigen::MatrixX3d sample_surface(const MatrixX3fR& vertices, const MatrixX3iR& faces, int count,
                                std::uint64_t seed);

// Total area of the faces.
double surface_area(const MatrixX3fR& vertices, const MatrixX3iR& faces);

}  // namespace meshinv::metrics
