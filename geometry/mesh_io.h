#pragma once
// Textured mesh files. Reading goes through OpenMesh's readers (OBJ with its MTL, PLY, OFF, STL).
// Writing is our own, because OpenMesh's writers write no MTL, no texture reference and no PLY
// wedge UVs, and print only 6 decimals: OBJ + MTL (`map_Kd`) + texture, and binary PLY in
// MeshLab's layout (`comment TextureFile`, face `texcoord` lists), each with per-corner UVs.
#include <string>

#include "geometry/image_io.h"
#include "geometry/mesh.h"

namespace meshinv {

// Writes `mesh` with its wedge UVs and `texture` next to it, atomically (all files or none):
// - `*.obj`: the OBJ, a `.mtl` of the same stem, and the texture as `<stem>.png`;
// - `*.ply`: the PLY and the texture as `<stem>.png`.
// Throws meshinv::Error naming the file for another extension or an unwritable place.
void write_textured_mesh(const std::string& path, const Mesh& mesh, const Image& texture);

// Reads a mesh with OpenMesh; per-corner UVs are kept when the file has them (OBJ `vt`).
// Throws meshinv::Error naming `path` if it is missing or unreadable or has no faces.
Mesh read_mesh(const std::string& path);

}  // namespace meshinv
