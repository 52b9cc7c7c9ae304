#pragma once
// The postprocess of a textured mesh file into another (meshinv postprocess): read, weld, check,
// subdivide, write, with the report of what was found and changed.
#include <optional>
#include <string>

#include "geometry/postprocess/postprocess.h"

namespace meshinv::postprocess {

struct PostprocessFiles {
  std::string input;                   // OBJ or PLY with wedge UVs
  std::string output;                  // out.obj (+ .mtl + .png) or out.ply (+ .png)
  std::optional<std::string> texture;  // default: the texture the input names
  std::optional<std::string> report;   // postprocess_report_json() of the result, if given
};

// Postprocesses `files.input` into `files.output` (and the report). Problems of the input throw
// meshinv::Error naming `files.input`; the report tells the file's faces from those kept (a face
// OpenMesh refuses makes the input no 2-manifold, and its warning comes first). The report is
// staged before the mesh is written, so an unwritable report path fails before the mesh appears.
PostprocessReport postprocess_file(const PostprocessFiles& files,
                                   const PostprocessOptions& options);

}  // namespace meshinv::postprocess
