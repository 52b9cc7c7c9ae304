#pragma once
// Our OpenMesh `Mesh` ↔ CGAL's Surface_mesh, for the CGAL algorithms of post-processing. The wedge
// UVs travel as the halfedge property `h:uv`, with our convention (mesh.h): the UV of the halfedge
// pointing *to* a vertex inside a face is that face corner's UV.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include "geometry/mesh.h"

namespace meshinv::postprocess {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
using SurfaceUv = Kernel::Point_2;

// Name of the Surface_mesh halfedge property holding the wedge UVs.
inline constexpr char kUvProperty[] = "h:uv";

// Same vertices, faces and corner order (vertex i ↔ vertex i, face f ↔ face f), with `h:uv`.
// Throws meshinv::Error if a face cannot be added (OpenMesh admits no such mesh, so never in
// practice).
SurfaceMesh to_surface_mesh(const Mesh& mesh);

// Back to our mesh, in Surface_mesh index order (garbage removed first: call
// `collect_garbage()` or pass a mesh without removed elements). Corner UVs come from `h:uv`
// when the property exists, else are left at (0, 0). Normals updated.
// Throws meshinv::Error if OpenMesh refuses a face (a non-manifold vertex configuration).
Mesh from_surface_mesh(const SurfaceMesh& surface);

}  // namespace meshinv::postprocess
