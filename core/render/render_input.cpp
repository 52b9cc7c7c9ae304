#include "core/render/render_input.h"

#include "geometry/error.h"
#include "geometry/image_io.h"
#include "geometry/mesh_io.h"
#include "geometry/mesh_texture_path.h"
#include "geometry/texture_image.h"
#include "geometry/unit_ball_fit.h"

namespace meshinv::render {

RenderInput read_render_input(const std::string& mesh_path,
                              const std::optional<std::string>& texture_path, bool fit,
                              const std::function<void(const std::string&)>& warn) {
  const MeshFile mesh_file = read_mesh(mesh_path);
  const std::string dropped = dropped_faces_warning(mesh_file, mesh_path);
  if (!dropped.empty()) warn(dropped);
  if (!mesh_file.has_wedge_uvs)
    throw file_error(mesh_path, "has no texture coordinates to render with");
  RenderInput input{extract_mesh_arrays(mesh_file.mesh), {}};
  if (fit) fit_into_unit_ball(input.mesh.vertices);
  input.texture =
      texture_from_image(read_image(mesh_texture_path(mesh_file, mesh_path, texture_path)));
  return input;
}

}  // namespace meshinv::render
