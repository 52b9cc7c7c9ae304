#include "geometry/mesh_texture_path.h"

#include <filesystem>

#include "geometry/error.h"

namespace meshinv {

std::string mesh_texture_path(const MeshFile& mesh, const std::string& mesh_path,
                              const std::optional<std::string>& given) {
  if (given) return *given;
  if (mesh.texture_file.empty()) {
    throw file_error(mesh_path, "names no texture; give one with --texture");
  }
  return (std::filesystem::path(mesh_path).parent_path() / mesh.texture_file).string();
}

}  // namespace meshinv
