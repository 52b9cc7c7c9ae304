#pragma once
// Seam welding: one vertex per position, so that a mesh whose file splits vertices along UV seams
// (or the symmetry seam) becomes a closed, consistently and outward oriented 2-manifold, with the
// wedge UVs kept per corner. Our template sphere and every mesh decoded from it already share
// their seam vertices (2 + (rings − 1)·segments of them): welding finds nothing to do there.
#include "geometry/mesh.h"

namespace meshinv::postprocess {

struct WeldReport {
  int merged_vertices = 0;  // vertices that became another one (same position within tolerance)
  int collapsed_faces = 0;  // faces dropped because two of their corners became one vertex
  int reversed_faces = 0;   // faces turned to agree with their neighbours or to face outward
  // Vertices CGAL's soup orientation duplicated because their faces do not form one fan (or meet
  // at an edge of more than two faces): the mesh stays a 2-manifold, but is not welded there.
  int split_vertices = 0;
};

// Merges each vertex into the first earlier vertex within `tolerance` (Euclidean; 0: bit-identical
// positions), drops faces that collapse, orients the faces consistently
// (CGAL::Polygon_mesh_processing::orient_polygon_soup) and turns every closed component that
// bounds a negative volume outward. Corner UVs move with their corners; vertex order is kept
// (merged vertices and unused ones removed, split ones appended). Normals updated.
// Throws meshinv::Error for a negative or non-finite tolerance.
WeldReport weld_seams(Mesh& mesh, double tolerance);

}  // namespace meshinv::postprocess
