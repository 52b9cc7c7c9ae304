#include "geometry/postprocess/postprocess.h"

#include <cmath>

#include "geometry/error.h"

namespace meshinv::postprocess {
namespace {

double bounding_box_diagonal(const Mesh& mesh) {
  Mesh::Point low = mesh.point(*mesh.vertices_begin()), high = low;
  for (const Mesh::VertexHandle v : mesh.vertices()) {
    low.minimize(mesh.point(v));
    high.maximize(mesh.point(v));
  }
  return double((high - low).norm());
}

std::vector<std::string> warnings_for(const PostprocessReport& report) {
  std::vector<std::string> warnings;
  const MeshChecks& out = report.output;
  if (!out.closed) {
    warnings.push_back("the mesh is not closed: " + std::to_string(out.boundary_edges) +
                       " boundary edges");
  }
  if (!out.two_manifold) {
    warnings.push_back("the mesh is not a 2-manifold: " +
                       std::to_string(out.non_manifold_vertices) + " non-manifold vertices");
  }
  if (out.inward_components > 0) {
    warnings.push_back(std::to_string(out.inward_components) +
                       " closed components bound a negative volume (inward facing)");
  }
  if (out.self_intersecting) {
    warnings.push_back("the mesh intersects itself: " + std::to_string(out.self_intersections) +
                       " pairs of faces");
  }
  if (out.degenerate_faces > 0) {
    warnings.push_back(std::to_string(out.degenerate_faces) + " degenerate faces");
  }
  if (report.weld.split_vertices > 0) {
    warnings.push_back(std::to_string(report.weld.split_vertices) +
                       " vertices were split to keep the mesh a 2-manifold (non-manifold input)");
  }
  return warnings;
}

}  // namespace

PostprocessReport postprocess(Mesh& mesh, const PostprocessOptions& options) {
  if (mesh.n_faces() == 0) throw Error("post-processing: the mesh has no faces");
  if (!(options.weld_tolerance >= 0) || !std::isfinite(options.weld_tolerance)) {
    throw Error("post-processing: weld tolerance must be finite and >= 0, got " +
                std::to_string(options.weld_tolerance));
  }
  if (options.subdivision_levels < 0 || options.subdivision_levels > kMaxSubdivisionLevels) {
    throw Error("post-processing: subdivision levels must be in [0, " +
                std::to_string(kMaxSubdivisionLevels) + "], got " +
                std::to_string(options.subdivision_levels));
  }
  PostprocessReport report;
  report.input = check_mesh(mesh);
  if (options.weld) {
    report.weld = weld_seams(mesh, options.weld_tolerance * bounding_box_diagonal(mesh));
    if (mesh.n_faces() == 0) {
      throw Error(
          "post-processing: every face collapsed when welding (the mesh has no area at "
          "the weld tolerance)");
    }
  }
  subdivide(mesh, options.scheme, options.subdivision_levels);
  report.output = check_mesh(mesh);
  report.warnings = warnings_for(report);
  return report;
}

}  // namespace meshinv::postprocess
