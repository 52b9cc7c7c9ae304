#include "geometry/mesh_map_decoder.h"

#include <string>

#include "geometry/error.h"

namespace meshinv {
namespace {

MatrixX2fR rows_of(const MatrixX2fR& all, const std::vector<int>& ids) {
  MatrixX2fR selected(Eigen::Index(ids.size()), 2);
  for (size_t i = 0; i < ids.size(); ++i) selected.row(Eigen::Index(i)) = all.row(ids[i]);
  return selected;
}

}  // namespace

MeshMapDecoder::MeshMapDecoder(const Mesh& template_mesh, int mesh_map_width, int mesh_map_height)
    : template_vertices_(extract_mesh_arrays(template_mesh).vertices),
      symmetry_(find_mirror_symmetry(template_vertices_)),
      independent_(symmetry_.independent()),
      frames_(compute_local_frames(template_vertices_)),
      sampler_(rows_of(topology_uvs(template_mesh), independent_), mesh_map_width,
               mesh_map_height) {}

MatrixX3fR MeshMapDecoder::vertices(const PlanarMap& mesh_map) const {
  if (mesh_map.channels != 3) {
    throw Error("mesh map has " + std::to_string(mesh_map.channels) + " channels, expected 3");
  }
  const Eigen::MatrixXf coefficients = sampler_.sample(mesh_map);
  const MatrixX3fR independent_displacements =
      frame_displacements(frames_, independent_, coefficients);
  return template_vertices_ + symmetrize_displacements(symmetry_, independent_displacements);
}

PlanarMap MeshMapDecoder::vertices_adjoint(const MatrixX3fR& vertex_gradient) const {
  const MatrixX3fR independent_gradient =
      symmetrize_displacements_adjoint(symmetry_, vertex_gradient);
  return sampler_.sample_adjoint(
      frame_displacements_adjoint(frames_, independent_, independent_gradient));
}

}  // namespace meshinv
