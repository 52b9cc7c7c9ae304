#include "geometry/assets/canonical_frame.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "geometry/error.h"

namespace meshinv {
namespace {

// Closest point to p on triangle abc (Ericson, Real-Time Collision Detection, 5.1.5).
Eigen::Vector3f closest_point_on_triangle(const Eigen::Vector3f& p, const Eigen::Vector3f& a,
                                          const Eigen::Vector3f& b, const Eigen::Vector3f& c) {
  const Eigen::Vector3f ab = b - a, ac = c - a, ap = p - a;
  const float d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3f bp = p - b;
  const float d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3f cp = p - c;
  const float d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  }
  const float denominator = 1.0f / (va + vb + vc);
  return a + ab * (vb * denominator) + ac * (vc * denominator);
}

Eigen::Vector3f point(const Mesh& mesh, Mesh::VertexHandle v) {
  const Mesh::Point& p = mesh.point(v);
  return {p[0], p[1], p[2]};
}

}  // namespace

Eigen::Matrix3f parse_axis_mapping(const std::string& text) {
  auto bad = [&](const std::string& why) {
    return Error("axis mapping '" + text + "': " + why +
                 " (expected three signed axes such as x,-z,y)");
  };
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Zero();
  std::stringstream in(text);
  std::string item;
  int row = 0;
  while (std::getline(in, item, ',')) {
    item.erase(std::remove_if(item.begin(), item.end(), ::isspace), item.end());
    float sign = 1;
    if (!item.empty() && (item[0] == '-' || item[0] == '+')) {
      sign = item[0] == '-' ? -1.0f : 1.0f;
      item.erase(0, 1);
    }
    if (item.size() != 1 || item[0] < 'x' || item[0] > 'z') throw bad("'" + item + "' is no axis");
    if (row >= 3) throw bad("more than three axes");
    rotation(row++, item[0] - 'x') = sign;
  }
  if (row != 3) throw bad("fewer than three axes");
  if (!(rotation.transpose() * rotation).isIdentity(1e-6f)) throw bad("an axis repeats");
  if (rotation.determinant() < 0) throw bad("it mirrors the asset (determinant −1)");
  return rotation;
}

CanonicalPlacement canonicalise(Mesh& mesh, const Eigen::Matrix3f& rotation) {
  CanonicalPlacement placement;
  placement.rotation = rotation;
  Eigen::Vector3f low = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity());
  Eigen::Vector3f high = -low;
  for (const Mesh::VertexHandle v : mesh.vertices()) {
    const Eigen::Vector3f p = rotation * point(mesh, v);
    if (!p.allFinite()) throw Error("asset has a non-finite vertex position");
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  const float half_extent = 0.5f * (high - low).maxCoeff();
  if (!(half_extent > 0)) throw Error("asset has no extent (all vertices at one point)");
  placement.centre = 0.5f * (low + high);
  placement.scale = kCanonicalHalfExtent / half_extent;
  for (const Mesh::VertexHandle v : mesh.vertices()) {
    const Eigen::Vector3f p = (rotation * point(mesh, v) - placement.centre) * placement.scale;
    mesh.set_point(v, Mesh::Point(p.x(), p.y(), p.z()));
  }
  mesh.update_normals();
  return placement;
}

SymmetryError mirror_symmetry_error(const Mesh& mesh, int max_vertices) {
  std::vector<std::array<Eigen::Vector3f, 3>> triangles;
  triangles.reserve(mesh.n_faces());
  for (const Mesh::FaceHandle f : mesh.faces()) {
    std::array<Eigen::Vector3f, 3> t;
    int k = 0;
    for (const Mesh::VertexHandle v : mesh.fv_range(f)) t[size_t(k++)] = point(mesh, v);
    triangles.push_back(t);
  }
  SymmetryError error;
  const size_t count = mesh.n_vertices();
  const size_t stride = std::max<size_t>(1, count / size_t(std::max(1, max_vertices)));
  size_t measured = 0;
  double sum = 0;
  for (size_t i = 0; i < count; i += stride) {
    Eigen::Vector3f p = point(mesh, Mesh::VertexHandle(int(i)));
    p.x() = -p.x();
    float best = std::numeric_limits<float>::infinity();
    for (const auto& t : triangles) {
      best = std::min(best, (closest_point_on_triangle(p, t[0], t[1], t[2]) - p).squaredNorm());
    }
    const float distance = std::sqrt(best);
    sum += distance;
    error.max = std::max(error.max, distance);
    ++measured;
  }
  error.mean = measured > 0 ? float(sum / double(measured)) : 0.0f;
  return error;
}

}  // namespace meshinv
