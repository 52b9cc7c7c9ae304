#pragma once
// A mesh the user gives meshinv render, as the renderer takes it: arrays with wedge UVs and the
// texture map.
#include <functional>
#include <optional>
#include <string>

#include "geometry/mesh_arrays.h"
#include "geometry/planar_map.h"

namespace meshinv::render {

struct RenderInput {
  MeshArrays mesh;
  PlanarMap texture;
};

// The mesh in `mesh_path` with the texture `texture_path` (default: the one the mesh file
// names), centred and scaled into the unit ball if `fit`. Faces the file has but the mesh could
// not keep are told to `warn` (as soon as the mesh is read); a mesh without texture coordinates
// or texture throws meshinv::Error naming `mesh_path`.
RenderInput read_render_input(const std::string& mesh_path,
                              const std::optional<std::string>& texture_path, bool fit,
                              const std::function<void(const std::string&)>& warn);

}  // namespace meshinv::render
