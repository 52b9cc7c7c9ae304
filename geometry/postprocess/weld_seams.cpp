#include "geometry/postprocess/weld_seams.h"

#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

#include "geometry/error.h"

namespace meshinv::postprocess {
namespace {

using Point = std::array<double, 3>;
using Triangle = std::array<std::size_t, 3>;
using CornerUvs = std::array<Mesh::TexCoord2D, 3>;

// For each vertex, the first earlier vertex within `tolerance` (itself if none), found through a
// grid of `tolerance`-sized cells (27 neighbouring cells per query).
std::vector<std::size_t> weld_targets(const Mesh& mesh, double tolerance) {
  std::vector<std::size_t> target(mesh.n_vertices());
  if (tolerance == 0) {
    std::map<std::tuple<float, float, float>, std::size_t> first;
    for (const Mesh::VertexHandle v : mesh.vertices()) {
      const Mesh::Point& p = mesh.point(v);
      target[size_t(v.idx())] =
          first.emplace(std::make_tuple(p[0], p[1], p[2]), size_t(v.idx())).first->second;
    }
    return target;
  }
  using Cell = std::tuple<long long, long long, long long>;
  struct CellHash {
    std::size_t operator()(const Cell& c) const {
      return std::size_t(std::get<0>(c) * 73856093LL ^ std::get<1>(c) * 19349663LL ^
                         std::get<2>(c) * 83492791LL);
    }
  };
  std::unordered_map<Cell, std::vector<std::size_t>, CellHash> grid;
  const auto cell_of = [&](const Mesh::Point& p, int axis) {
    return (long long)std::floor(double(p[axis]) / tolerance);
  };
  for (const Mesh::VertexHandle v : mesh.vertices()) {
    const Mesh::Point& p = mesh.point(v);
    const long long cx = cell_of(p, 0), cy = cell_of(p, 1), cz = cell_of(p, 2);
    std::size_t found = size_t(v.idx());
    for (long long dx = -1; dx <= 1 && found == size_t(v.idx()); ++dx) {
      for (long long dy = -1; dy <= 1 && found == size_t(v.idx()); ++dy) {
        for (long long dz = -1; dz <= 1 && found == size_t(v.idx()); ++dz) {
          const auto it = grid.find(Cell(cx + dx, cy + dy, cz + dz));
          if (it == grid.end()) continue;
          for (const std::size_t w : it->second) {
            const Mesh::Point d = mesh.point(Mesh::VertexHandle(int(w))) - p;
            if (std::sqrt(double(d.sqrnorm())) <= tolerance) {
              found = w;
              break;
            }
          }
        }
      }
    }
    target[size_t(v.idx())] = found;
    if (found == size_t(v.idx())) grid[Cell(cx, cy, cz)].push_back(found);
  }
  return target;
}

// Told by CGAL which polygons it reversed; copied by value into the orienter, hence the pointer.
struct ReversalVisitor : CGAL::Polygon_mesh_processing::Default_orientation_visitor {
  std::vector<char>* reversed;
  void polygon_orientation_reversed(std::size_t polygon) { (*reversed)[polygon] ^= 1; }
};

// Label of each triangle's vertex-connected component (after orientation, vertices that join
// separate fans have been split, so this is edge connectivity).
std::vector<std::size_t> triangle_components(const std::vector<Triangle>& triangles,
                                             std::size_t point_count, std::size_t& count) {
  std::vector<std::size_t> parent(point_count);
  for (std::size_t i = 0; i < point_count; ++i) parent[i] = i;
  const auto root = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (const Triangle& t : triangles) {
    parent[root(t[1])] = root(t[0]);
    parent[root(t[2])] = root(t[0]);
  }
  std::vector<std::size_t> label_of_root(point_count, std::size_t(-1));
  std::vector<std::size_t> component(triangles.size());
  count = 0;
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    std::size_t& label = label_of_root[root(triangles[f][0])];
    if (label == std::size_t(-1)) label = count++;
    component[f] = label;
  }
  return component;
}

// Reverses every closed component that bounds a negative volume; returns the reversed faces.
int orient_closed_components_outward(const std::vector<Point>& points,
                                     std::vector<Triangle>& triangles,
                                     std::vector<CornerUvs>& uvs) {
  std::size_t count = 0;
  const std::vector<std::size_t> component = triangle_components(triangles, points.size(), count);
  std::vector<double> volume(count, 0.0);
  std::map<std::pair<std::size_t, std::size_t>, int> edge_faces;
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    const Point& a = points[triangles[f][0]];
    const Point& b = points[triangles[f][1]];
    const Point& c = points[triangles[f][2]];
    volume[component[f]] +=
        (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
         a[2] * (b[0] * c[1] - b[1] * c[0])) /
        6.0;
    for (int k = 0; k < 3; ++k) {
      const std::size_t i = triangles[f][size_t(k)], j = triangles[f][size_t((k + 1) % 3)];
      ++edge_faces[std::minmax(i, j)];
    }
  }
  std::vector<char> closed(count, 1);
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const std::size_t i = triangles[f][size_t(k)], j = triangles[f][size_t((k + 1) % 3)];
      if (edge_faces[std::minmax(i, j)] != 2) closed[component[f]] = 0;
    }
  }
  int reversed = 0;
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    if (!closed[component[f]] || volume[component[f]] >= 0) continue;
    std::reverse(triangles[f].begin(), triangles[f].end());
    std::reverse(uvs[f].begin(), uvs[f].end());
    ++reversed;
  }
  return reversed;
}

}  // namespace

WeldReport weld_seams(Mesh& mesh, double tolerance) {
  if (!(tolerance >= 0) || !std::isfinite(tolerance)) {
    throw Error("weld tolerance must be a finite distance >= 0, got " + std::to_string(tolerance));
  }
  WeldReport report;
  const std::vector<std::size_t> target = weld_targets(mesh, tolerance);

  // The soup: the welded vertices that faces use, in vertex order; triangles with corner UVs.
  std::vector<Triangle> triangles;
  std::vector<CornerUvs> uvs;
  triangles.reserve(mesh.n_faces());
  uvs.reserve(mesh.n_faces());
  std::vector<char> used(mesh.n_vertices(), 0);
  for (const Mesh::FaceHandle f : mesh.faces()) {
    Triangle t;
    CornerUvs corner_uvs;
    int k = 0;
    for (const Mesh::HalfedgeHandle h : mesh.fh_range(f)) {
      t[size_t(k)] = target[size_t(mesh.to_vertex_handle(h).idx())];
      corner_uvs[size_t(k)] = mesh.texcoord2D(h);
      ++k;
    }
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) {
      ++report.collapsed_faces;
      continue;
    }
    for (const std::size_t v : t) used[v] = 1;
    triangles.push_back(t);
    uvs.push_back(corner_uvs);
  }
  std::vector<std::size_t> point_of_vertex(mesh.n_vertices(), std::size_t(-1));
  std::vector<Point> points;
  for (const Mesh::VertexHandle v : mesh.vertices()) {
    if (target[size_t(v.idx())] != size_t(v.idx())) ++report.merged_vertices;
    if (!used[size_t(v.idx())]) continue;
    point_of_vertex[size_t(v.idx())] = points.size();
    const Mesh::Point& p = mesh.point(v);
    points.push_back({double(p[0]), double(p[1]), double(p[2])});
  }
  for (Triangle& t : triangles) {
    for (std::size_t& v : t) v = point_of_vertex[v];
  }

  std::vector<char> reversed(triangles.size(), 0);
  ReversalVisitor visitor;
  visitor.reversed = &reversed;
  const std::size_t welded_points = points.size();
  CGAL::Polygon_mesh_processing::orient_polygon_soup(points, triangles,
                                                     CGAL::parameters::visitor(visitor));
  report.split_vertices = int(points.size() - welded_points);
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    if (!reversed[f]) continue;
    std::reverse(uvs[f].begin(), uvs[f].end());
    ++report.reversed_faces;
  }
  report.reversed_faces += orient_closed_components_outward(points, triangles, uvs);

  Mesh welded;
  for (const Point& p : points) {
    welded.add_vertex(Mesh::Point(float(p[0]), float(p[1]), float(p[2])));
  }
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    const Mesh::VertexHandle corners[3] = {Mesh::VertexHandle(int(triangles[f][0])),
                                           Mesh::VertexHandle(int(triangles[f][1])),
                                           Mesh::VertexHandle(int(triangles[f][2]))};
    const Mesh::FaceHandle face = welded.add_face(corners[0], corners[1], corners[2]);
    if (!face.is_valid()) {
      throw Error("seam welding: OpenMesh refused oriented face " + std::to_string(f));
    }
    for (const Mesh::HalfedgeHandle h : welded.fh_range(face)) {
      for (int k = 0; k < 3; ++k) {
        if (welded.to_vertex_handle(h) == corners[k]) welded.set_texcoord2D(h, uvs[f][size_t(k)]);
      }
    }
  }
  welded.update_normals();
  mesh = std::move(welded);
  return report;
}

}  // namespace meshinv::postprocess
