#pragma once
// The half-edge mesh type of meshinv: OpenMesh's triangle mesh with per-corner (wedge) UVs stored
// on halfedges, as OpenMesh's OBJ reader does: the texcoord of the halfedge pointing *to* a vertex
// inside a face is that face corner's UV. OpenMesh is the source of truth for topology.
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

namespace meshinv {

struct MeshTraits : public OpenMesh::DefaultTraits {
  HalfedgeAttributes(OpenMesh::Attributes::TexCoord2D | OpenMesh::Attributes::PrevHalfedge);
  FaceAttributes(OpenMesh::Attributes::Normal);
  VertexAttributes(OpenMesh::Attributes::Normal);
};

using Mesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;

}  // namespace meshinv
