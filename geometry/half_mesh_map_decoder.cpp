#include "geometry/half_mesh_map_decoder.h"

#include <string>
#include <utility>

#include "geometry/error.h"
#include "geometry/half_map.h"

namespace meshinv {

HalfMeshMapDecoder::HalfMeshMapDecoder(const Mesh& template_mesh, int mesh_map_size)
    : size_(mesh_map_size), decoder_(template_mesh, mesh_map_size, mesh_map_size) {
  if (mesh_map_size < 4 || mesh_map_size % 4 != 0) {
    throw Error("half mesh map: the full map side must be a positive multiple of 4, got " +
                std::to_string(mesh_map_size));
  }
}

MatrixX3fR HalfMeshMapDecoder::vertices(const PlanarMap& half_map, PlanarMap* full_map) const {
  if (half_map.channels != 3 || half_map.height != size_ || half_map.width != size_ / 2) {
    throw Error("half mesh map: expected 3 x " + std::to_string(size_) + " x " +
                std::to_string(size_ / 2) + ", got " + std::to_string(half_map.channels) + " x " +
                std::to_string(half_map.height) + " x " + std::to_string(half_map.width));
  }
  PlanarMap adjusted = half_map;
  adjust_poles(adjusted);
  PlanarMap full = symmetrize_half_map(adjusted);
  MatrixX3fR result = decoder_.vertices(full);
  if (full_map) *full_map = std::move(full);
  return result;
}

PlanarMap HalfMeshMapDecoder::vertices_adjoint(const MatrixX3fR& vertex_gradient) const {
  PlanarMap gradient = symmetrize_half_map_adjoint(decoder_.vertices_adjoint(vertex_gradient));
  adjust_poles_adjoint(gradient);
  return gradient;
}

}  // namespace meshinv
