#include "geometry/metrics/voxel_iou.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <optional>
#include <vector>

#include "geometry/error.h"
#include "geometry/metrics/parity_occupancy.h"

namespace meshinv::metrics {
namespace {

// Exact predicates: the parity of a ray through a vertex or an edge must be decided exactly.
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;

// The surface as a CGAL halfedge mesh, or the reason it cannot be a closed solid.
std::optional<SurfaceMesh> closed_surface(const MatrixX3fR& vertices, const MatrixX3iR& faces,
                                          std::string& problem) {
  SurfaceMesh surface;
  if (faces.rows() == 0) {
    problem = "has no face";
    return std::nullopt;
  }
  for (Eigen::Index v = 0; v < vertices.rows(); ++v) {
    surface.add_vertex(Kernel::Point_3(vertices(v, 0), vertices(v, 1), vertices(v, 2)));
  }
  int refused = 0;
  for (Eigen::Index f = 0; f < faces.rows(); ++f) {
    const SurfaceMesh::Face_index added =
        surface.add_face(SurfaceMesh::Vertex_index(std::uint32_t(faces(f, 0))),
                         SurfaceMesh::Vertex_index(std::uint32_t(faces(f, 1))),
                         SurfaceMesh::Vertex_index(std::uint32_t(faces(f, 2))));
    if (added == SurfaceMesh::null_face()) ++refused;
  }
  if (refused > 0) {
    problem = "not a manifold surface: " + std::to_string(refused) +
              " faces on non-manifold or inconsistently oriented edges";
    return std::nullopt;
  }
  int boundary = 0;
  for (const SurfaceMesh::Edge_index e : surface.edges()) {
    if (surface.is_border(e)) ++boundary;
  }
  if (boundary > 0) {
    problem = "not closed: " + std::to_string(boundary) + " boundary edges";
    return std::nullopt;
  }
  int pinched = 0;
  for (const SurfaceMesh::Vertex_index v : surface.vertices()) {
    if (!surface.is_isolated(v) &&
        CGAL::Polygon_mesh_processing::is_non_manifold_vertex(v, surface)) {
      ++pinched;
    }
  }
  if (pinched > 0) {
    problem = "not a manifold surface: " + std::to_string(pinched) + " non-manifold vertices";
    return std::nullopt;
  }
  problem.clear();
  return surface;
}

// Occupancy of the grid (parity_occupancy.h's layout) by one surface: exact for a closed one, by
// the parity vote otherwise (recorded in `method` and `result`'s note).
std::vector<std::uint8_t> occupancy(const MatrixX3fR& vertices, const MatrixX3iR& faces,
                                    const std::string& name, const Eigen::Vector3d& low,
                                    const Eigen::Vector3d& step, int n, std::string& method,
                                    VoxelIou& result) {
  std::string problem;
  const std::optional<SurfaceMesh> surface = closed_surface(vertices, faces, problem);
  if (!surface) {
    method = kParityVoteInside;
    result.approximate = true;
    result.note += (result.note.empty() ? "" : "; ") + name + " " + problem;
    return parity_vote_occupancy(vertices, faces, low, step, n);
  }
  method = kExactInside;
  const CGAL::Side_of_triangle_mesh<SurfaceMesh, Kernel> inside(*surface);
  std::vector<std::uint8_t> cells(size_t(n) * size_t(n) * size_t(n));
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < n; ++k) {
        const Kernel::Point_3 centre(low[0] + (i + 0.5) * step[0], low[1] + (j + 0.5) * step[1],
                                     low[2] + (k + 0.5) * step[2]);
        cells[(size_t(i) * size_t(n) + size_t(j)) * size_t(n) + size_t(k)] =
            inside(centre) != CGAL::ON_UNBOUNDED_SIDE ? 1 : 0;
      }
    }
  }
  return cells;
}

}  // namespace

std::string closed_surface_problem(const MatrixX3fR& vertices, const MatrixX3iR& faces) {
  std::string problem;
  closed_surface(vertices, faces, problem);
  return problem;
}

VoxelIou voxel_iou(const MatrixX3fR& a_vertices, const MatrixX3iR& a_faces,
                   const std::string& a_name, const MatrixX3fR& b_vertices,
                   const MatrixX3iR& b_faces, const std::string& b_name, int resolution) {
  if (resolution < 2 || resolution > 1024) {
    throw Error("the voxel resolution must be in [2, 1024], got " + std::to_string(resolution));
  }
  VoxelIou result;
  result.resolution = resolution;
  if (a_faces.rows() == 0 || b_faces.rows() == 0) {
    result.reason = (a_faces.rows() == 0 ? a_name : b_name) + " has no face";
    return result;
  }
  if (!a_vertices.allFinite() || !b_vertices.allFinite()) {
    result.reason = (a_vertices.allFinite() ? b_name : a_name) + " has a non-finite vertex";
    return result;
  }
  const Eigen::RowVector3f low =
      a_vertices.colwise().minCoeff().cwiseMin(b_vertices.colwise().minCoeff());
  const Eigen::RowVector3f high =
      a_vertices.colwise().maxCoeff().cwiseMax(b_vertices.colwise().maxCoeff());
  const Eigen::Vector3d origin = low.cast<double>().transpose();
  const Eigen::Vector3d step = (high - low).cast<double>().transpose() / double(resolution);
  // Refused before the queries: a grid whose float extent overflows has no cell centres, and
  // CGAL's exact inside test must not be left to decide on them (finding F3).
  if (!step.allFinite()) {
    result.reason = "the surfaces' extent overflows: not voxelised";
    return result;
  }
  const std::vector<std::uint8_t> a =
      occupancy(a_vertices, a_faces, a_name, origin, step, resolution, result.a_method, result);
  const std::vector<std::uint8_t> b =
      occupancy(b_vertices, b_faces, b_name, origin, step, resolution, result.b_method, result);
  for (size_t c = 0; c < a.size(); ++c) {
    result.inside_a += a[c];
    result.inside_b += b[c];
    result.intersection += a[c] && b[c];
    result.united += a[c] || b[c];
  }
  result.computed = true;
  result.iou = result.united > 0 ? double(result.intersection) / double(result.united) : 0;
  return result;
}

}  // namespace meshinv::metrics
