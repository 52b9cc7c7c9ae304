#include "geometry/local_frames.h"

#include <Eigen/Geometry>

namespace meshinv {
LocalFrames compute_local_frames(const MatrixX3fR& template_vertices) {
  const Eigen::Index n_vertices = template_vertices.rows();
  LocalFrames frames{MatrixX3fR(n_vertices, 3), MatrixX3fR::Zero(n_vertices, 3),
                     MatrixX3fR::Zero(n_vertices, 3)};
  // The poles are the lowest and highest vertices, not those where n × y vanishes: Blender's
  // north pole is (−0, 1, 1e-6), whose n × y is tiny but not zero.
  Eigen::Index south = 0, north = 0;
  template_vertices.col(1).minCoeff(&south);
  template_vertices.col(1).maxCoeff(&north);
  const Eigen::Vector3f up(0.0f, 1.0f, 0.0f);
  for (Eigen::Index i = 0; i < n_vertices; ++i) {
    const Eigen::Vector3f n = template_vertices.row(i).transpose().normalized();
    frames.normal.row(i) = n.transpose();
    if (i == south || i == north) continue;
    const Eigen::Vector3f t = n.cross(up).normalized();
    frames.tangent.row(i) = t.transpose();
    frames.bitangent.row(i) = n.cross(t).transpose();
  }
  return frames;
}

MatrixX3fR frame_displacements(const LocalFrames& frames, const std::vector<int>& vertex_ids,
                               const Eigen::MatrixXf& coefficients) {
  MatrixX3fR displacements(Eigen::Index(vertex_ids.size()), 3);
  for (size_t i = 0; i < vertex_ids.size(); ++i) {
    const int v = vertex_ids[i];
    const Eigen::Index r = Eigen::Index(i);
    displacements.row(r) = coefficients(r, 0) * frames.normal.row(v) +
                           coefficients(r, 1) * frames.tangent.row(v) +
                           coefficients(r, 2) * frames.bitangent.row(v);
  }
  return displacements;
}

Eigen::MatrixXf frame_displacements_adjoint(const LocalFrames& frames,
                                            const std::vector<int>& vertex_ids,
                                            const MatrixX3fR& displacement_gradient) {
  Eigen::MatrixXf coefficients(Eigen::Index(vertex_ids.size()), 3);
  for (size_t i = 0; i < vertex_ids.size(); ++i) {
    const int v = vertex_ids[i];
    const Eigen::Index r = Eigen::Index(i);
    const auto g = displacement_gradient.row(r);
    coefficients(r, 0) = g.dot(frames.normal.row(v));
    coefficients(r, 1) = g.dot(frames.tangent.row(v));
    coefficients(r, 2) = g.dot(frames.bitangent.row(v));
  }
  return coefficients;
}

}  // namespace meshinv
