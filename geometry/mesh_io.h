#pragma once
// Textured mesh files. OBJ (with its MTL), OFF and STL are read by OpenMesh; PLY by our reader
// (ply_io.h). Writing is our own, because OpenMesh's OBJ writer writes no MTL and no texture
// reference and prints only 6 decimals: OBJ + MTL (`map_Kd`) + texture, and binary PLY in
// MeshLab's layout, each with per-corner UVs.
#include <string>

#include "geometry/image_io.h"
#include "geometry/mesh.h"

namespace meshinv {

// Writes `mesh` with its wedge UVs and `texture` next to it, atomically (all files or none):
// - `*.obj`: the OBJ, a `.mtl` of the same stem, and the texture as `<stem>.png`;
// - `*.ply`: the PLY and the texture as `<stem>.png`.
// Throws meshinv::Error naming the file for another extension or an unwritable place.
// Every write is checked (a full disk is an error, not a truncated file).
void write_textured_mesh(const std::string& path, const Mesh& mesh, const Image& texture);

// The same, staged in `output`: the files appear when `output` commits, with the others there.
void write_textured_mesh(StagedOutput& output, const std::string& path, const Mesh& mesh,
                         const Image& texture);

// Reads a mesh; per-corner UVs and the texture name are kept when the file has them.
// Throws meshinv::Error naming `path` if it is missing or unreadable or has no faces, and naming
// the vertex for a coordinate that is not finite or beyond ±1e18 (kMaxVertexCoordinate), and for
// OBJ the line of a face index past the vertices or texture coordinates. Faces the mesh cannot
// keep are counted in the MeshFile (dropped_faces_warning).
MeshFile read_mesh(const std::string& path);

// "PATH: K of the file's N triangles were not kept (…)", or empty when every face was kept.
std::string dropped_faces_warning(const MeshFile& file, const std::string& path);

}  // namespace meshinv
