#pragma once
// The half-edge mesh type of meshinv: OpenMesh's triangle mesh with per-corner (wedge) UVs stored
// on halfedges, as OpenMesh's OBJ reader does: the texcoord of the halfedge pointing *to* a vertex
// inside a face is that face corner's UV. OpenMesh is the source of truth for topology.
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <string>

namespace meshinv {

struct MeshTraits : public OpenMesh::DefaultTraits {
  HalfedgeAttributes(OpenMesh::Attributes::TexCoord2D | OpenMesh::Attributes::PrevHalfedge);
  FaceAttributes(OpenMesh::Attributes::Normal);
  VertexAttributes(OpenMesh::Attributes::Normal);
};

using Mesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;

// Vertex coordinates a mesh file may hold: finite and within this magnitude, so that squared
// distances between points stay finite in float, which welding, bounding boxes and normals need.
inline constexpr double kMaxVertexCoordinate = 1e18;

// A mesh as read from a file, with what the file says about its texture.
struct MeshFile {
  Mesh mesh;
  bool has_wedge_uvs = false;
  std::string texture_file;  // as the file names it (relative to the file), empty if none
  // The triangles the file lists (polygons split into fans) and those `mesh` could not keep:
  // degenerate ones (a corner repeated) and ones the half-edge structure refuses (a third face
  // on an edge, a duplicate face, a vertex whose faces form no fan).
  int file_triangles = 0;
  int degenerate_triangles = 0;
  int non_manifold_triangles = 0;
};

}  // namespace meshinv
