#pragma once
// The mesh map of a pseudo-GT item (mesh_map.npy): the generator's full 3 × 32 × 32 map
// (method-reference §2.1, mesh_resolution 32), float32, as the mesh fit makes it and training
// reads it.
#include <string>

#include "geometry/planar_map.h"

namespace meshinv::pseudogt {

// The side of the generator's mesh map: the one definition of the 32.
inline constexpr int kMeshMapSize = 32;

// Writes `map` (3 × 32 × 32) to `path`.
void write_mesh_map(const std::string& path, const PlanarMap& map);

// Throws meshinv::Error naming `path` for another shape or a non-finite value.
PlanarMap read_mesh_map(const std::string& path);

}  // namespace meshinv::pseudogt
