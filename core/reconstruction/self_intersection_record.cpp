#include "core/reconstruction/self_intersection_record.h"

#include "geometry/mesh_arrays.h"
#include "geometry/postprocess/mesh_checks.h"

namespace meshinv::reconstruction {
namespace {

int self_intersections(const Mesh& template_mesh, const MatrixX3fR& vertices) {
  Mesh mesh = template_mesh;
  set_mesh_vertices(mesh, vertices);
  return postprocess::check_mesh(mesh).self_intersections;
}

}  // namespace

std::string SelfIntersectionRecord::status() const {
  if (remaining > 0) return "remaining " + std::to_string(remaining);
  if (before_refinement.value_or(decoded) == 0 && decoded == 0) return "none found";
  if (decoded == 0) return "removed by refinement";
  return "repaired";
}

SelfIntersectionRecord self_intersection_record(const Mesh& template_mesh,
                                                const inversion::InversionResult& result,
                                                const postprocess::PostprocessReport& written) {
  SelfIntersectionRecord record;
  if (result.refinement) {
    record.before_refinement =
        self_intersections(template_mesh, result.refinement->vertices_before);
  }
  record.unfolded_mirror_pairs = result.unfolded_mirror_pairs;
  record.remaining = written.output.self_intersections;
  record.decoded = result.unfolded_mirror_pairs > 0
                       ? self_intersections(template_mesh, result.unfolded_vertices_before)
                       : written.input.self_intersections;
  return record;
}

}  // namespace meshinv::reconstruction
