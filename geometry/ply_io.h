#pragma once
// PLY in MeshLab's textured layout: `comment TextureFile <name>`, vertex x y z, and per face a
// `vertex_indices` list and an optional `texcoord` list (u0 v0 u1 v1 u2 v2, the wedge UVs).
// Our own reader and writer because OpenMesh 9's PLY reader loses sync on face `texcoord`
// lists (it fails or invents faces on MeshLab's files) and its writer has no wedge UVs.
#include <string>

#include "geometry/mesh.h"

namespace meshinv {

// Reads ASCII or binary little-endian PLY; other elements and properties are skipped, polygons
// are split into triangle fans. Throws meshinv::Error naming `path` when it is missing, not PLY,
// truncated, big-endian, or lacks vertex positions or faces, and naming the vertex for a
// coordinate that is not finite or beyond ±kMaxVertexCoordinate. Faces the mesh cannot keep are
// counted in the MeshFile, not dropped silently.
MeshFile read_ply(const std::string& path);

// Writes binary little-endian PLY with wedge UVs and the texture reference to `temporary` (not
// staged: callers stage it with the files that belong to it); errors name `path`, the
// destination the user gave.
void write_ply(const std::string& temporary, const std::string& path, const Mesh& mesh,
               const std::string& texture_file);

}  // namespace meshinv
