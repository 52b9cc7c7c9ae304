#include "geometry/template_sphere.h"

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "geometry/error.h"

namespace meshinv {
namespace {

struct Corner {
  Mesh::VertexHandle vertex;
  Mesh::TexCoord2D uv;
};

void add_textured_face(Mesh& mesh, const std::array<Corner, 3>& corners) {
  const Mesh::FaceHandle face =
      mesh.add_face(corners[0].vertex, corners[1].vertex, corners[2].vertex);
  for (Mesh::FaceHalfedgeIter it = mesh.fh_iter(face); it.is_valid(); ++it) {
    const Mesh::VertexHandle to = mesh.to_vertex_handle(*it);
    for (const Corner& corner : corners) {
      if (corner.vertex == to) mesh.set_texcoord2D(*it, corner.uv);
    }
  }
}

}  // namespace

Mesh make_template_sphere(int rings, int segments) {
  if (rings < 2 || segments < 3 || rings > kMaxTemplateSide || segments > kMaxTemplateSide) {
    throw Error("template sphere: needs 2 to " + std::to_string(kMaxTemplateSide) +
                " rings and 3 to " + std::to_string(kMaxTemplateSide) + " segments (got rings = " +
                std::to_string(rings) + ", segments = " + std::to_string(segments) + ")");
  }
  const double pi = std::acos(-1.0);
  Mesh mesh;

  const Mesh::VertexHandle south = mesh.add_vertex(Mesh::Point(0.0f, -1.0f, 0.0f));
  // ring_vertices[k][j] for k = 1..rings−1 (index 0 unused), j = 0..segments−1.
  std::vector<std::vector<Mesh::VertexHandle>> ring_vertices(rings);
  for (int k = 1; k < rings; ++k) {
    const double v = double(k) / rings;
    for (int j = 0; j < segments; ++j) {
      const double u = double(j) / segments;
      const double radius = std::sin(pi * v);
      ring_vertices[k].push_back(mesh.add_vertex(
          Mesh::Point(float(-radius * std::cos(2 * pi * u)), float(-std::cos(pi * v)),
                      float(radius * std::sin(2 * pi * u)))));
    }
  }
  const Mesh::VertexHandle north = mesh.add_vertex(Mesh::Point(0.0f, 1.0f, 0.0f));

  // Corner (k, j) with j = segments meaning the seam vertex seen from the u = 1 side.
  auto corner = [&](int k, int j) {
    return Corner{ring_vertices[k][j % segments],
                  Mesh::TexCoord2D(float(double(j) / segments), float(double(k) / rings))};
  };
  auto pole_corner = [&](Mesh::VertexHandle pole, int j, float v) {
    return Corner{pole, Mesh::TexCoord2D(float((2.0 * j + 1) / (2.0 * segments)), v)};
  };

  for (int j = 0; j < segments; ++j) {
    add_textured_face(mesh, {pole_corner(south, j, 0.0f), corner(1, j + 1), corner(1, j)});
  }
  for (int k = 1; k + 1 < rings; ++k) {
    for (int j = 0; j < segments; ++j) {
      const Corner c00 = corner(k, j), c10 = corner(k, j + 1);
      const Corner c01 = corner(k + 1, j), c11 = corner(k + 1, j + 1);
      // The two x halves use opposite diagonals (mirror symmetry). Which half gets which follows
      // Blender's export of the official templates: u ∈ [0.25, 0.75] (x > 0) splits along
      // (u0,v1)–(u1,v0) for 16 rings and along (u0,v0)–(u1,v1) for 31; we extend it by parity.
      const bool positive_x_half = 4 * j >= segments && 4 * (j + 1) <= 3 * segments;
      if (positive_x_half == (rings % 2 == 0)) {
        add_textured_face(mesh, {c00, c10, c01});
        add_textured_face(mesh, {c10, c11, c01});
      } else {
        add_textured_face(mesh, {c00, c10, c11});
        add_textured_face(mesh, {c00, c11, c01});
      }
    }
  }
  for (int j = 0; j < segments; ++j) {
    add_textured_face(
        mesh, {corner(rings - 1, j), corner(rings - 1, j + 1), pole_corner(north, j, 1.0f)});
  }
  mesh.update_normals();
  return mesh;
}

}  // namespace meshinv
