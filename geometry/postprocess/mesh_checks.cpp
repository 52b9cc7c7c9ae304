#include "geometry/postprocess/mesh_checks.h"

#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>

#include <iterator>
#include <utility>
#include <vector>

#include "geometry/postprocess/surface_mesh_conversion.h"

namespace meshinv::postprocess {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Face = SurfaceMesh::Face_index;

// Signed volume of each face-connected component (divergence theorem, origin-based tetrahedra;
// meaningful for the closed ones only).
std::vector<double> component_volumes(const SurfaceMesh& surface,
                                      const SurfaceMesh::Property_map<Face, std::size_t>& component,
                                      std::size_t components) {
  std::vector<double> volume(components, 0.0);
  for (const Face f : surface.faces()) {
    auto h = surface.halfedge(f);
    const Kernel::Point_3& a = surface.point(surface.source(h));
    const Kernel::Point_3& b = surface.point(surface.target(h));
    const Kernel::Point_3& c = surface.point(surface.target(surface.next(h)));
    const double det = a.x() * (b.y() * c.z() - b.z() * c.y()) -
                       a.y() * (b.x() * c.z() - b.z() * c.x()) +
                       a.z() * (b.x() * c.y() - b.y() * c.x());
    volume[component[f]] += det / 6.0;
  }
  return volume;
}

}  // namespace

MeshChecks check_mesh(const Mesh& mesh) {
  SurfaceMesh surface = to_surface_mesh(mesh);
  MeshChecks checks;
  checks.vertices = int(surface.number_of_vertices());
  checks.faces = int(surface.number_of_faces());
  for (const SurfaceMesh::Edge_index e : surface.edges()) {
    if (surface.is_border(e)) ++checks.boundary_edges;
  }
  for (const SurfaceMesh::Vertex_index v : surface.vertices()) {
    if (surface.is_isolated(v)) {
      ++checks.isolated_vertices;
    } else if (PMP::is_non_manifold_vertex(v, surface)) {
      ++checks.non_manifold_vertices;
    }
  }
  checks.euler_characteristic =
      int(surface.number_of_vertices()) - int(surface.number_of_edges()) + checks.faces;

  auto component = surface.add_property_map<Face, std::size_t>("f:component", 0).first;
  const std::size_t components = PMP::connected_components(surface, component);
  checks.components = int(components);

  for (const Face f : surface.faces()) {
    if (PMP::is_degenerate_triangle_face(f, surface)) ++checks.degenerate_faces;
  }
  std::vector<std::pair<Face, Face>> intersecting;
  PMP::self_intersections(surface, std::back_inserter(intersecting));
  checks.self_intersections = int(intersecting.size());
  checks.self_intersecting = !intersecting.empty();

  checks.closed = checks.boundary_edges == 0;
  checks.two_manifold = checks.non_manifold_vertices == 0;
  // Boundary edges per component decide which volumes mean something.
  std::vector<bool> component_closed(components, true);
  for (const SurfaceMesh::Halfedge_index h : surface.halfedges()) {
    if (surface.is_border(h)) {
      component_closed[component[surface.face(surface.opposite(h))]] = false;
    }
  }
  const std::vector<double> volumes = component_volumes(surface, component, components);
  for (std::size_t c = 0; c < components; ++c) {
    if (!component_closed[c]) continue;
    checks.volume += volumes[c];
    if (volumes[c] < 0) ++checks.inward_components;
  }
  checks.outward_oriented = checks.closed && checks.inward_components == 0;
  return checks;
}

}  // namespace meshinv::postprocess
