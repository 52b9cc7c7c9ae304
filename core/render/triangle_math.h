#pragma once
// 2D triangle quantities of the rasterizer and their derivatives w.r.t. the three vertices:
// signed area, barycentric coordinates, squared distance from a point to the triangle's boundary.
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>

namespace meshinv::render {

using Vec2 = Eigen::Vector2f;

// Twice the signed area of (a, b, c); positive when CCW (NDC: x right, y up).
inline float doubled_area(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
}

// d(doubled_area(q0, q1, q2)) / d q_i, for i = 0, 1, 2.
inline std::array<Vec2, 3> doubled_area_gradient(const Vec2& q0, const Vec2& q1, const Vec2& q2) {
  return {Vec2(q1.y() - q2.y(), q2.x() - q1.x()), Vec2(q2.y() - q0.y(), q0.x() - q2.x()),
          Vec2(q0.y() - q1.y(), q1.x() - q0.x())};
}

// Barycentric coordinates of p in (v0, v1, v2) given twice its signed area (≠ 0).
inline Eigen::Vector3f barycentrics(const Vec2& p, const std::array<Vec2, 3>& v, float area2) {
  const float inv = 1.0f / area2;
  return {doubled_area(p, v[1], v[2]) * inv, doubled_area(v[0], p, v[2]) * inv,
          doubled_area(v[0], v[1], p) * inv};
}

// Barycentric coordinates of the pixel centres of a width × height image as affine functions of
// the pixel (col, row): w = c + x·(col − col0) + y·(row − row0), 3 FMAs per pixel. The anchor
// (col0, row0) is the pixel nearest the face's centroid, so that all three terms stay of the
// order of the weights themselves (anchored at pixel (0, 0) a small face cancels catastrophically
// in float). Coefficients are computed in double from the NDC vertices.
struct BarycentricPlanes {
  Eigen::Vector3f c, x, y;
  int col0 = 0, row0 = 0;
  Eigen::Vector3f at(int col, int row) const {
    return c + x * float(col - col0) + y * float(row - row0);
  }
};

inline BarycentricPlanes barycentric_planes(const std::array<Vec2, 3>& v, float area2, int width,
                                            int height) {
  // a_i(p) = doubled_area(p, v_{i+1}, v_{i+2}) = α + β·p.x + γ·p.y, and p is affine in (col, row):
  // p.x = (2·col + 1 − W)/W, p.y = (H − 2·row − 1)/H.
  BarycentricPlanes planes;
  const double cx = (double(v[0].x()) + v[1].x() + v[2].x()) / 3;
  const double cy = (double(v[0].y()) + v[1].y() + v[2].y()) / 3;
  // Clamped so that the int conversion is defined for far off-screen faces.
  planes.col0 = int(std::lround(std::clamp((cx * width + width - 1) / 2, -1e6, 1e6)));
  planes.row0 = int(std::lround(std::clamp((height - 1 - cy * height) / 2, -1e6, 1e6)));
  const double px = (2.0 * planes.col0 + 1 - width) / width;
  const double py = (height - 2.0 * planes.row0 - 1) / height;
  for (int i = 0; i < 3; ++i) {
    const Vec2& a = v[size_t((i + 1) % 3)];
    const Vec2& b = v[size_t((i + 2) % 3)];
    const double alpha = double(a.x()) * b.y() - double(b.x()) * a.y();
    const double beta = double(a.y()) - b.y(), gamma = double(b.x()) - a.x();
    planes.c[i] = float((alpha + beta * px + gamma * py) / area2);
    planes.x[i] = float(beta * (2.0 / width) / area2);
    planes.y[i] = float(gamma * (-2.0 / height) / area2);
  }
  return planes;
}

// Accumulates into grad_v[j] the gradient w.r.t. the vertices of Σ_i g_w[i]·w_i(p), where w are
// the barycentrics of p in v (area2 = doubled_area(v)). w_i = a_i / A with a_i the doubled area
// of v with v_i replaced by p.
inline void barycentrics_backward(const Vec2& p, const std::array<Vec2, 3>& v, float area2,
                                  const Eigen::Vector3f& g_w, std::array<Vec2, 3>& grad_v) {
  const float inv = 1.0f / area2;
  const Eigen::Vector3f w = barycentrics(p, v, area2);
  // d/dv_j of a_i / A = (da_i/dv_j − w_i dA/dv_j) / A.
  const std::array<Vec2, 3> dA = doubled_area_gradient(v[0], v[1], v[2]);
  const float g_dot_w = g_w.dot(w);
  for (int j = 0; j < 3; ++j) grad_v[size_t(j)] -= g_dot_w * inv * dA[size_t(j)];
  for (int i = 0; i < 3; ++i) {
    std::array<Vec2, 3> q = v;
    q[size_t(i)] = p;
    const std::array<Vec2, 3> da = doubled_area_gradient(q[0], q[1], q[2]);
    for (int j = 0; j < 3; ++j) {
      if (j != i) grad_v[size_t(j)] += g_w[i] * inv * da[size_t(j)];
    }
  }
}

// A triangle's edges e_i = v_{i+1} − v_i with 1/|e_i|², precomputed once per face for the
// distance queries of the soft pass.
struct TriangleEdges {
  std::array<Vec2, 3> edge;
  std::array<float, 3> inverse_length2;
};

inline TriangleEdges triangle_edges(const std::array<Vec2, 3>& v) {
  TriangleEdges e;
  for (size_t i = 0; i < 3; ++i) {
    e.edge[i] = v[(i + 1) % 3] - v[i];
    const float length2 = e.edge[i].squaredNorm();
    e.inverse_length2[i] = length2 > 0 ? 1.0f / length2 : 0.0f;
  }
  return e;
}

// Squared distance from p to the boundary of triangle v as DIB-R measures it: the minimum over the
// squared distances to the three vertices and to each edge where the perpendicular foot falls on
// the segment. `feature` receives what attains it: 0..2 vertex i, 3..5 edge (i, i+1), and `t` the
// foot's parameter on that edge.
inline float boundary_distance2(const Vec2& p, const std::array<Vec2, 3>& v,
                                const TriangleEdges& edges, int& feature, float& t) {
  float best = (p - v[0]).squaredNorm();
  feature = 0;
  t = 0;
  for (int i = 1; i < 3; ++i) {
    const float d = (p - v[size_t(i)]).squaredNorm();
    if (d < best) best = d, feature = i;
  }
  for (size_t i = 0; i < 3; ++i) {
    if (edges.inverse_length2[i] == 0) continue;
    const Vec2 r = p - v[i];
    const float s = r.dot(edges.edge[i]) * edges.inverse_length2[i];
    if (s < 0 || s > 1) continue;
    const float d = (r - s * edges.edge[i]).squaredNorm();
    if (d < best) best = d, feature = 3 + int(i), t = s;
  }
  return best;
}

inline float boundary_distance2(const Vec2& p, const std::array<Vec2, 3>& v, int& feature,
                                float& t) {
  return boundary_distance2(p, v, triangle_edges(v), feature, t);
}

// 1 − exp(−x) for x = σ·d² ≥ 0: the probability that a face misses the pixel in the soft
// silhouette. Beyond x = 17, exp(−x) < 2⁻²⁴ and the float result is exactly 1 (most faces in a
// pixel's expanded box are that far); above 0.5 the result is ≥ 0.39, so 1 − expf loses nothing
// and is cheaper than expm1f, which only the near faces (tiny x) need.
inline float soft_miss(float x) {
  if (x > 17.0f) return 1.0f;
  return x > 0.5f ? 1.0f - std::exp(-x) : -std::expm1(-x);
}

// The point of triangle v nearest to p for a boundary_distance2 feature and t, as weights of two
// corners: foot = weight[0]·v[corner[0]] + weight[1]·v[corner[1]] (a vertex feature: weights 1, 0).
// The gradient of boundary_distance2 = |p − foot|² w.r.t. v[corner[k]] is −2·weight[k]·(p − foot):
// at an edge's perpendicular foot d(d²)/dt = 0, so t's own dependence on the corners drops out.
struct BoundaryFoot {
  int corner[2];
  float weight[2];
};

inline BoundaryFoot boundary_foot(int feature, float t) {
  if (feature < 3) return {{feature, feature}, {1.0f, 0.0f}};
  const int i = feature - 3;
  return {{i, (i + 1) % 3}, {1 - t, t}};
}

}  // namespace meshinv::render
