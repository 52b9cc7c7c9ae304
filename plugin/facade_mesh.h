#pragma once
// The facade's TexturedMesh (plain per-corner arrays, meshinv_facade.h) to and from meshinv's
// meshes (geometry/mesh_arrays.h).
#include <string>

#include "geometry/mesh.h"
#include "geometry/mesh_arrays.h"
#include "plugin/meshinv_facade.h"

namespace meshinv::facade {

// `mesh` as plain arrays, texture_path made absolute.
TexturedMesh textured_mesh(const Mesh& mesh, const std::string& texture_path);

// The arrays with each face corner its own UV. Throws meshinv::Error when their sizes disagree or
// there is no face.
MeshArrays mesh_arrays(const TexturedMesh& mesh);

}  // namespace meshinv::facade
