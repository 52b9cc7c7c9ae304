#include "geometry/postprocess/subdivide.h"

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <vector>

#include "geometry/error.h"

namespace meshinv::postprocess {
namespace {

using Point = Eigen::Vector3d;
using Uv = Mesh::TexCoord2D;
constexpr double kPi = 3.14159265358979323846;

// A triangle of the refined mesh: vertex indices and their corner UVs.
struct Corner {
  int vertex;
  Uv uv;
};
using Triangle = std::array<Corner, 3>;

Point position(const Mesh& mesh, Mesh::VertexHandle v) {
  const Mesh::Point& p = mesh.point(v);
  return Point(p[0], p[1], p[2]);
}

Uv midpoint(const Uv& a, const Uv& b) { return 0.5f * (a + b); }

Mesh build(const std::vector<Point>& points, const std::vector<Triangle>& triangles) {
  Mesh refined;
  // Closed-mesh Euler count for the edges; reserving avoids regrowing every property array.
  refined.reserve(points.size(), points.size() + triangles.size(), triangles.size());
  for (const Point& p : points) {
    refined.add_vertex(Mesh::Point(float(p.x()), float(p.y()), float(p.z())));
  }
  for (const Triangle& t : triangles) {
    const Mesh::VertexHandle corners[3] = {Mesh::VertexHandle(t[0].vertex),
                                           Mesh::VertexHandle(t[1].vertex),
                                           Mesh::VertexHandle(t[2].vertex)};
    const Mesh::FaceHandle face = refined.add_face(corners[0], corners[1], corners[2]);
    if (!face.is_valid()) throw Error("subdivision produced a face OpenMesh refuses");
    for (const Mesh::HalfedgeHandle h : refined.fh_range(face)) {
      for (int k = 0; k < 3; ++k) {
        if (refined.to_vertex_handle(h) == corners[k]) refined.set_texcoord2D(h, t[size_t(k)].uv);
      }
    }
  }
  refined.update_normals();
  return refined;
}

// Loop's vertex rule: the two boundary neighbours on a boundary, β-weighted ring inside.
Point loop_vertex(const Mesh& mesh, Mesh::VertexHandle v) {
  const Point p = position(mesh, v);
  if (mesh.is_boundary(v)) {
    Point sum = Point::Zero();
    int boundary_neighbours = 0;
    for (const Mesh::HalfedgeHandle h : mesh.voh_range(v)) {
      if (mesh.is_boundary(mesh.edge_handle(h))) {
        sum += position(mesh, mesh.to_vertex_handle(h));
        ++boundary_neighbours;
      }
    }
    // A vertex where two boundaries meet (non-manifold) is a corner: it stays.
    return boundary_neighbours == 2 ? Point(0.75 * p + 0.125 * sum) : p;
  }
  Point sum = Point::Zero();
  int n = 0;
  for (const Mesh::VertexHandle w : mesh.vv_range(v)) {
    sum += position(mesh, w);
    ++n;
  }
  const double c = 0.375 + 0.25 * std::cos(2 * kPi / n);
  const double beta = (0.625 - c * c) / n;
  return (1 - n * beta) * p + beta * sum;
}

Point loop_edge(const Mesh& mesh, Mesh::EdgeHandle e) {
  const Mesh::HalfedgeHandle h = mesh.halfedge_handle(e, 0), o = mesh.halfedge_handle(e, 1);
  const Point a = position(mesh, mesh.to_vertex_handle(h));
  const Point b = position(mesh, mesh.to_vertex_handle(o));
  if (mesh.is_boundary(e)) return 0.5 * (a + b);
  const Point c = position(mesh, mesh.to_vertex_handle(mesh.next_halfedge_handle(h)));
  const Point d = position(mesh, mesh.to_vertex_handle(mesh.next_halfedge_handle(o)));
  return 0.375 * (a + b) + 0.125 * (c + d);
}

Mesh loop_step(const Mesh& mesh) {
  const int vertex_count = int(mesh.n_vertices());
  std::vector<Point> points(mesh.n_vertices() + mesh.n_edges());
  for (const Mesh::VertexHandle v : mesh.vertices()) points[size_t(v.idx())] = loop_vertex(mesh, v);
  for (const Mesh::EdgeHandle e : mesh.edges()) {
    points[size_t(vertex_count + e.idx())] = loop_edge(mesh, e);
  }
  std::vector<Triangle> triangles;
  triangles.reserve(4 * mesh.n_faces());
  for (const Mesh::FaceHandle f : mesh.faces()) {
    // Corner k is the target of halfedge k; the edge point between corners k and k+1 sits on
    // halfedge k+1.
    std::array<Corner, 3> corner;
    std::array<Corner, 3> edge_point;  // between corner k and corner k+1
    int k = 0;
    for (const Mesh::HalfedgeHandle h : mesh.fh_range(f)) {
      corner[size_t(k++)] = {mesh.to_vertex_handle(h).idx(), mesh.texcoord2D(h)};
    }
    k = 0;
    for (const Mesh::HalfedgeHandle h : mesh.fh_range(f)) {
      const int from = (k + 2) % 3, to = k;  // halfedge k runs corner k−1 → corner k
      edge_point[size_t(from)] = {vertex_count + mesh.edge_handle(h).idx(),
                                  midpoint(corner[size_t(from)].uv, corner[size_t(to)].uv)};
      ++k;
    }
    triangles.push_back({corner[0], edge_point[0], edge_point[2]});
    triangles.push_back({corner[1], edge_point[1], edge_point[0]});
    triangles.push_back({corner[2], edge_point[2], edge_point[1]});
    triangles.push_back({edge_point[0], edge_point[1], edge_point[2]});
  }
  return build(points, triangles);
}

Point sqrt3_vertex(const Mesh& mesh, Mesh::VertexHandle v) {
  const Point p = position(mesh, v);
  if (mesh.is_boundary(v)) return p;
  Point sum = Point::Zero();
  int n = 0;
  for (const Mesh::VertexHandle w : mesh.vv_range(v)) {
    sum += position(mesh, w);
    ++n;
  }
  const double alpha = (4 - 2 * std::cos(2 * kPi / n)) / 9;
  return (1 - alpha) * p + (alpha / n) * sum;
}

Mesh sqrt3_step(const Mesh& mesh) {
  const int vertex_count = int(mesh.n_vertices());
  std::vector<Point> points(mesh.n_vertices() + mesh.n_faces());
  std::vector<Uv> centroid_uv(mesh.n_faces());
  for (const Mesh::VertexHandle v : mesh.vertices()) {
    points[size_t(v.idx())] = sqrt3_vertex(mesh, v);
  }
  for (const Mesh::FaceHandle f : mesh.faces()) {
    Point sum = Point::Zero();
    Uv uv_sum(0, 0);
    for (const Mesh::HalfedgeHandle h : mesh.fh_range(f)) {
      sum += position(mesh, mesh.to_vertex_handle(h));
      uv_sum += mesh.texcoord2D(h);
    }
    points[size_t(vertex_count + f.idx())] = sum / 3.0;
    centroid_uv[size_t(f.idx())] = uv_sum / 3.0f;
  }
  const auto centroid = [&](Mesh::FaceHandle f) {
    return Corner{vertex_count + f.idx(), centroid_uv[size_t(f.idx())]};
  };
  // Halfedge h runs a → b inside its face; the corner UV of a is that of h's predecessor.
  const auto from_corner = [&](Mesh::HalfedgeHandle h) {
    return Corner{mesh.from_vertex_handle(h).idx(), mesh.texcoord2D(mesh.prev_halfedge_handle(h))};
  };
  const auto to_corner = [&](Mesh::HalfedgeHandle h) {
    return Corner{mesh.to_vertex_handle(h).idx(), mesh.texcoord2D(h)};
  };

  std::vector<Triangle> triangles;
  triangles.reserve(3 * mesh.n_faces());
  for (const Mesh::EdgeHandle e : mesh.edges()) {
    const Mesh::HalfedgeHandle h = mesh.halfedge_handle(e, 0), o = mesh.halfedge_handle(e, 1);
    const bool seam = !mesh.is_boundary(e) &&
                      (mesh.texcoord2D(h) != mesh.texcoord2D(mesh.prev_halfedge_handle(o)) ||
                       mesh.texcoord2D(o) != mesh.texcoord2D(mesh.prev_halfedge_handle(h)));
    if (mesh.is_boundary(e) || seam) {
      for (const Mesh::HalfedgeHandle side : {h, o}) {
        if (mesh.is_boundary(side)) continue;
        triangles.push_back({centroid(mesh.face_handle(side)), from_corner(side), to_corner(side)});
      }
      continue;
    }
    // The flip: a → b in face 1 (centroid c1, on its left), b → a in face 2 (c2): triangles
    // (a, c2, c1) and (c2, b, c1); UV charts agree along the edge, so corners of a and b may be
    // taken from either face.
    const Corner c1 = centroid(mesh.face_handle(h)), c2 = centroid(mesh.face_handle(o));
    triangles.push_back({from_corner(h), c2, c1});
    triangles.push_back({c2, to_corner(h), c1});
  }
  return build(points, triangles);
}

}  // namespace

SubdivisionScheme parse_subdivision_scheme(const std::string& name) {
  if (name == "loop") return SubdivisionScheme::loop;
  if (name == "sqrt3") return SubdivisionScheme::sqrt3;
  throw Error("unknown subdivision scheme '" + name + "' (valid: loop, sqrt3)");
}

std::string to_string(SubdivisionScheme scheme) {
  return scheme == SubdivisionScheme::loop ? "loop" : "sqrt3";
}

void subdivide(Mesh& mesh, SubdivisionScheme scheme, int levels) {
  if (levels < 0 || levels > kMaxSubdivisionLevels) {
    throw Error("subdivision levels must be in [0, " + std::to_string(kMaxSubdivisionLevels) +
                "], got " + std::to_string(levels));
  }
  for (int level = 0; level < levels; ++level) {
    mesh = scheme == SubdivisionScheme::loop ? loop_step(mesh) : sqrt3_step(mesh);
  }
}

}  // namespace meshinv::postprocess
