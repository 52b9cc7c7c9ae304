#include "geometry/postprocess/surface_mesh_conversion.h"

#include <string>
#include <vector>

#include "geometry/error.h"

namespace meshinv::postprocess {

SurfaceMesh to_surface_mesh(const Mesh& mesh) {
  SurfaceMesh surface;
  surface.reserve(SurfaceMesh::size_type(mesh.n_vertices()), SurfaceMesh::size_type(mesh.n_edges()),
                  SurfaceMesh::size_type(mesh.n_faces()));
  for (const Mesh::VertexHandle v : mesh.vertices()) {
    const Mesh::Point& p = mesh.point(v);
    surface.add_vertex(Kernel::Point_3(p[0], p[1], p[2]));
  }
  auto uv = surface.add_property_map<SurfaceMesh::Halfedge_index, SurfaceUv>(kUvProperty).first;
  std::vector<SurfaceMesh::Vertex_index> corners;
  std::vector<SurfaceUv> corner_uvs;
  for (const Mesh::FaceHandle f : mesh.faces()) {
    corners.clear();
    corner_uvs.clear();
    for (const Mesh::HalfedgeHandle h : mesh.fh_range(f)) {
      corners.push_back(SurfaceMesh::Vertex_index(unsigned(mesh.to_vertex_handle(h).idx())));
      const Mesh::TexCoord2D& t = mesh.texcoord2D(h);
      corner_uvs.push_back(SurfaceUv(t[0], t[1]));
    }
    const SurfaceMesh::Face_index face = surface.add_face(corners);
    if (face == SurfaceMesh::null_face()) {
      throw Error("Surface_mesh refused face " + std::to_string(f.idx()) + " of the mesh");
    }
    for (const SurfaceMesh::Halfedge_index h :
         surface.halfedges_around_face(surface.halfedge(face))) {
      for (size_t k = 0; k < corners.size(); ++k) {
        if (surface.target(h) == corners[k]) put(uv, h, corner_uvs[k]);
      }
    }
  }
  return surface;
}

Mesh from_surface_mesh(const SurfaceMesh& surface) {
  Mesh mesh;
  for (const SurfaceMesh::Vertex_index v : surface.vertices()) {
    const Kernel::Point_3& p = surface.point(v);
    mesh.add_vertex(Mesh::Point(float(p.x()), float(p.y()), float(p.z())));
  }
  const auto [uv, has_uv] =
      surface.property_map<SurfaceMesh::Halfedge_index, SurfaceUv>(kUvProperty);
  std::vector<Mesh::VertexHandle> corners;
  std::vector<Mesh::TexCoord2D> corner_uvs;
  for (const SurfaceMesh::Face_index f : surface.faces()) {
    corners.clear();
    corner_uvs.clear();
    for (const SurfaceMesh::Halfedge_index h : surface.halfedges_around_face(surface.halfedge(f))) {
      corners.push_back(Mesh::VertexHandle(int(surface.target(h))));
      const SurfaceUv t = has_uv ? get(uv, h) : SurfaceUv(0, 0);
      corner_uvs.push_back(Mesh::TexCoord2D(float(t.x()), float(t.y())));
    }
    const Mesh::FaceHandle face = mesh.add_face(corners);
    if (!face.is_valid()) {
      throw Error("OpenMesh refused face " + std::to_string(int(f)) +
                  " of the Surface_mesh (non-manifold vertex)");
    }
    for (const Mesh::HalfedgeHandle h : mesh.fh_range(face)) {
      for (size_t k = 0; k < corners.size(); ++k) {
        if (mesh.to_vertex_handle(h) == corners[k]) mesh.set_texcoord2D(h, corner_uvs[k]);
      }
    }
  }
  mesh.update_normals();
  return mesh;
}

}  // namespace meshinv::postprocess
