#pragma once
// A check of an OBJ file's own lines before OpenMesh reads it. OpenMesh's reader skips what it
// cannot use, with a line on stderr at most: a `v nan nan nan` line (and every face on it), faces
// with an index past the vertices, texture indices past the `vt` lines. This scan makes those a
// meshinv::Error naming the file and the line, and counts the triangles the file lists, so that
// faces OpenMesh then refuses can be reported.
#include <string>

#include "geometry/mesh.h"

namespace meshinv {

struct ObjScan {
  int vertices = 0;
  int triangles = 0;             // faces split into fans, as read_mesh triangulates them
  int degenerate_triangles = 0;  // of those, with a corner repeated
};

ObjScan scan_obj(const std::string& path);

}  // namespace meshinv
