#pragma once
// What a user of an editable mesh wants to know before editing or printing it: is it closed, a
// 2-manifold, outward oriented, free of self-intersections and degenerate faces?
#include "geometry/mesh.h"

namespace meshinv::postprocess {

struct MeshChecks {
  int vertices = 0;
  int faces = 0;
  int boundary_edges = 0;         // edges with one face; 0 ⇔ closed
  int non_manifold_vertices = 0;  // vertices whose faces form more than one fan
  int isolated_vertices = 0;      // vertices in no face
  int components = 0;             // face-connected components
  int euler_characteristic = 0;   // V − E + F (2 per closed genus-0 component)
  int degenerate_faces = 0;       // faces with collinear (or coincident) corners
  int self_intersections = 0;     // pairs of faces that intersect other than at shared elements
  int inward_components = 0;      // closed components that bound a negative volume
  double volume = 0;              // signed volume enclosed by the closed components
  bool closed = false;            // no boundary edge
  // Every edge has at most two faces (always true of a halfedge mesh) and every vertex one fan.
  bool two_manifold = false;
  // Adjacent faces agree in orientation (always true of a halfedge mesh: it cannot store a face
  // whose shared edge runs the same way as its neighbour's), and closed components point outward.
  bool outward_oriented = false;
  bool self_intersecting = false;
};

// Runs every check (CGAL's Polygon_mesh_processing for self-intersections, degeneracy,
// components and non-manifold vertices). The self-intersection test is a box intersection,
// O(F log F) in practice.
MeshChecks check_mesh(const Mesh& mesh);

}  // namespace meshinv::postprocess
