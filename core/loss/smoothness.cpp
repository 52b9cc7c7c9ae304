#include "core/loss/smoothness.h"

#include <Eigen/Geometry>
#include <string>

#include "geometry/error.h"

namespace meshinv::loss {

Smoothness::Smoothness(const Mesh& mesh) : vertex_count_(int(mesh.n_vertices())) {
  faces_.resize(Eigen::Index(mesh.n_faces()), 3);
  for (const auto f : mesh.faces()) {
    int k = 0;
    for (const auto v : mesh.fv_range(f)) {
      if (k == 3)
        throw Error("smoothness loss: face " + std::to_string(f.idx()) + " is not a triangle");
      faces_(f.idx(), k++) = v.idx();
    }
    if (k != 3)
      throw Error("smoothness loss: face " + std::to_string(f.idx()) + " is not a triangle");
  }
  for (const auto e : mesh.edges()) {
    if (mesh.is_boundary(e)) continue;
    adjacent_faces_.emplace_back(mesh.face_handle(mesh.halfedge_handle(e, 0)).idx(),
                                 mesh.face_handle(mesh.halfedge_handle(e, 1)).idx());
  }
}

SmoothnessValue Smoothness::evaluate(const MatrixX3fR& vertices) const {
  if (vertices.rows() != vertex_count_) {
    throw Error("smoothness loss: " + std::to_string(vertices.rows()) +
                " vertex positions for a mesh of " + std::to_string(vertex_count_) + " vertices");
  }
  const Eigen::Index nf = faces_.rows();
  // Per face: the cross product m, its clamped length and the unit normal.
  const size_t count = size_t(nf);
  std::vector<Eigen::Vector3d> u(count), v(count), normal(count);
  std::vector<double> length(count);
  for (Eigen::Index f = 0; f < nf; ++f) {
    const Eigen::Vector3d a = vertices.row(faces_(f, 0)).cast<double>().transpose();
    u[size_t(f)] = vertices.row(faces_(f, 1)).cast<double>().transpose() - a;
    v[size_t(f)] = vertices.row(faces_(f, 2)).cast<double>().transpose() - a;
    const Eigen::Vector3d m = u[size_t(f)].cross(v[size_t(f)]);
    length[size_t(f)] = std::max(m.norm(), kNormalEpsilon);
    normal[size_t(f)] = m / length[size_t(f)];
  }
  SmoothnessValue r;
  std::vector<Eigen::Vector3d> normal_gradient(count, Eigen::Vector3d::Zero());
  for (const auto& [f, g] : adjacent_faces_) {
    const double d = normal[size_t(f)].dot(normal[size_t(g)]) - 1;
    r.value += d * d;
    normal_gradient[size_t(f)] += 2 * d * normal[size_t(g)];
    normal_gradient[size_t(g)] += 2 * d * normal[size_t(f)];
  }
  Eigen::MatrixX3d gradient = Eigen::MatrixX3d::Zero(vertex_count_, 3);
  for (Eigen::Index f = 0; f < nf; ++f) {
    const Eigen::Vector3d& n = normal[size_t(f)];
    const Eigen::Vector3d& gn = normal_gradient[size_t(f)];
    // Through n = m / max(|m|, ε), then m = u × v with u = b − a, v = c − a.
    const Eigen::Vector3d gm = length[size_t(f)] > kNormalEpsilon
                                   ? Eigen::Vector3d((gn - n * n.dot(gn)) / length[size_t(f)])
                                   : Eigen::Vector3d(gn / kNormalEpsilon);
    const Eigen::Vector3d gu = v[size_t(f)].cross(gm), gv = gm.cross(u[size_t(f)]);
    gradient.row(faces_(f, 0)) -= (gu + gv).transpose();
    gradient.row(faces_(f, 1)) += gu.transpose();
    gradient.row(faces_(f, 2)) += gv.transpose();
  }
  r.gradient = gradient.cast<float>();
  return r;
}

}  // namespace meshinv::loss
