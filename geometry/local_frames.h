#pragma once
// Per-vertex local frames of the template (method-reference §1.5): n = normalize(p),
// t = normalize(n × (0, 1, 0)), b = n × t; t = b = 0 at the poles (the lowest and the highest
// vertex), which then move radially only.
#include <vector>

#include "geometry/mesh_arrays.h"

namespace meshinv {

struct LocalFrames {
  MatrixX3fR normal, tangent, bitangent;  // each #V by 3
};

LocalFrames compute_local_frames(const MatrixX3fR& template_vertices);

// Displacements (#rows by 3) c0·n + c1·t + c2·b for the frames of `vertex_ids` and coefficients
// `coefficients` (#rows by 3, row i for vertex_ids[i]).
MatrixX3fR frame_displacements(const LocalFrames& frames, const std::vector<int>& vertex_ids,
                               const Eigen::MatrixXf& coefficients);

// Adjoint: gradient w.r.t. the coefficients (#rows by 3) for displacement gradients (#rows by 3).
Eigen::MatrixXf frame_displacements_adjoint(const LocalFrames& frames,
                                            const std::vector<int>& vertex_ids,
                                            const MatrixX3fR& displacement_gradient);

}  // namespace meshinv
