#include "core/pseudogt/mesh_map_file.h"

#include <cmath>
#include <vector>

#include "geometry/error.h"
#include "geometry/npy.h"

namespace meshinv::pseudogt {
namespace {

constexpr size_t kChannels = 3;  // x, y, z

}  // namespace

void write_mesh_map(const std::string& path, const PlanarMap& map) {
  NpyArray<float> array;
  array.shape = {kChannels, size_t(kMeshMapSize), size_t(kMeshMapSize)};
  array.values.assign(map.values.data(), map.values.data() + map.values.size());
  write_npy(path, array);
}

PlanarMap read_mesh_map(const std::string& path) {
  const NpyArray<float> array = read_npy_float32(path);
  if (array.shape != std::vector<size_t>{kChannels, size_t(kMeshMapSize), size_t(kMeshMapSize)}) {
    throw file_error(path, "mesh map must have shape (3, 32, 32)");
  }
  PlanarMap map(int(kChannels), kMeshMapSize, kMeshMapSize);
  for (size_t i = 0; i < array.values.size(); ++i) {
    if (!std::isfinite(array.values[i])) throw file_error(path, "mesh map is not finite");
    map.values[Eigen::Index(i)] = array.values[i];
  }
  return map;
}

}  // namespace meshinv::pseudogt
