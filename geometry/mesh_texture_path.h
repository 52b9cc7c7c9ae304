#pragma once
// Which texture image goes with a mesh the user gave (render, postprocess): the one given on the
// command line, else the one the mesh file names, beside the mesh.
#include <optional>
#include <string>

#include "geometry/mesh_io.h"

namespace meshinv {

// `given` if there is one, else the mesh's own texture file resolved against the folder of
// `mesh_path`. Throws meshinv::Error naming `mesh_path` when neither exists.
std::string mesh_texture_path(const MeshFile& mesh, const std::string& mesh_path,
                              const std::optional<std::string>& given);

}  // namespace meshinv
