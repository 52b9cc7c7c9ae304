#pragma once
// 3D IoU of two solids by voxelisation: the centres of an N×N×N grid over the union of the two
// bounding boxes are classified inside/outside each surface with CGAL's Side_of_triangle_mesh
// (ray parity; a centre on the surface counts as inside), and
//   IoU = #(inside A and inside B) / #(inside A or inside B).
// Inside/outside is defined only for a closed surface. A surface with boundary edges or a
// non-manifold edge or vertex (which CGAL's halfedge mesh cannot hold) is voxelised instead by
// the 3-axis ray-parity vote of parity_occupancy.h, an approximation: the result then says which
// surface and why (`approximate`, `note`), so that a report can keep the two kinds apart.
#include <cstdint>
#include <string>

#include "geometry/mesh_arrays.h"

namespace meshinv::metrics {

inline constexpr int kDefaultVoxelResolution = 64;  // N of the N³ grid (issue 10)

// How the inside of one surface was decided.
inline constexpr char kExactInside[] = "side_of_triangle_mesh";
inline constexpr char kParityVoteInside[] = "parity_vote";

struct VoxelIou {
  bool computed = false;
  std::string reason;  // why not, when not computed: a surface without faces or with a non-finite
                       // vertex, or an extent that overflows (refused before the inside test)
  std::string a_method, b_method;  // kExactInside or kParityVoteInside
  bool approximate = false;        // a surface was not closed: parity vote
  std::string note;                // e.g. "asset not closed: 114 boundary edges"
  double iou = 0;
  int resolution = 0;
  std::int64_t inside_a = 0, inside_b = 0, intersection = 0, united = 0;
};

// Empty when `faces` of `vertices` form a closed, edge- and vertex-manifold triangle surface;
// else the problem in words (e.g. "not closed: 12 boundary edges").
std::string closed_surface_problem(const MatrixX3fR& vertices, const MatrixX3iR& faces);

// Surfaces named `a_name` and `b_name` in the note. Throws meshinv::Error for a resolution
// outside [2, 1024].
VoxelIou voxel_iou(const MatrixX3fR& a_vertices, const MatrixX3iR& a_faces,
                   const std::string& a_name, const MatrixX3fR& b_vertices,
                   const MatrixX3iR& b_faces, const std::string& b_name, int resolution);

}  // namespace meshinv::metrics
