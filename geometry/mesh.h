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

// A mesh as read from a file, with what the file says about its texture.
struct MeshFile {
  Mesh mesh;
  bool has_wedge_uvs = false;
  std::string texture_file;  // as the file names it (relative to the file), empty if none
};

}  // namespace meshinv
