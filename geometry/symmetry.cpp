#include "geometry/symmetry.h"

#include <cmath>
#include <limits>
#include <string>

#include "geometry/error.h"

namespace meshinv {
namespace {

constexpr float kMirrorPartnerTolerance = 1e-3f;

void check_rows(const MatrixX3fR& m, size_t expected, const char* what) {
  if (size_t(m.rows()) != expected) {
    throw Error(std::string(what) + " has " + std::to_string(m.rows()) + " rows, expected " +
                std::to_string(expected));
  }
}

}  // namespace

std::vector<int> MirrorSymmetry::independent() const {
  std::vector<int> result = positive;
  result.insert(result.end(), zero.begin(), zero.end());
  return result;
}

MirrorSymmetry find_mirror_symmetry(const MatrixX3fR& vertices, float tolerance) {
  MirrorSymmetry symmetry;
  symmetry.vertex_count = int(vertices.rows());
  for (int i = 0; i < vertices.rows(); ++i) {
    const float x = vertices(i, 0);
    if (x < -tolerance) symmetry.negative.push_back(i);
    if (std::abs(x) <= tolerance) symmetry.zero.push_back(i);
  }
  for (const int n : symmetry.negative) {
    const Eigen::RowVector3f mirrored(-vertices(n, 0), vertices(n, 1), vertices(n, 2));
    int best = -1;
    float best_distance = std::numeric_limits<float>::infinity();
    for (int i = 0; i < vertices.rows(); ++i) {
      const float d = (vertices.row(i) - mirrored).squaredNorm();
      if (d < best_distance) best_distance = d, best = i;
    }
    if (std::sqrt(best_distance) > kMirrorPartnerTolerance) {
      throw Error("mesh is not mirror-symmetric about x = 0: vertex " + std::to_string(n) +
                  " has no mirror partner");
    }
    symmetry.positive.push_back(best);
  }
  return symmetry;
}

MatrixX3fR symmetrize_displacements(const MirrorSymmetry& symmetry,
                                    const MatrixX3fR& independent_displacements) {
  const size_t n_pos = symmetry.positive.size();
  check_rows(independent_displacements, n_pos + symmetry.zero.size(), "independent displacements");
  MatrixX3fR full = MatrixX3fR::Zero(symmetry.vertex_count, 3);
  for (size_t i = 0; i < n_pos; ++i) {
    const auto d = independent_displacements.row(Eigen::Index(i));
    full.row(symmetry.positive[i]) = d;
    full.row(symmetry.negative[i]) << -d(0), d(1), d(2);
  }
  for (size_t i = 0; i < symmetry.zero.size(); ++i) {
    const auto d = independent_displacements.row(Eigen::Index(n_pos + i));
    full.row(symmetry.zero[i]) << 0.0f, d(1), d(2);
  }
  return full;
}

MatrixX3fR symmetrize_displacements_adjoint(const MirrorSymmetry& symmetry,
                                            const MatrixX3fR& displacement_gradient) {
  check_rows(displacement_gradient, size_t(symmetry.vertex_count), "displacement gradient");
  const size_t n_pos = symmetry.positive.size();
  MatrixX3fR independent(Eigen::Index(n_pos + symmetry.zero.size()), 3);
  for (size_t i = 0; i < n_pos; ++i) {
    const auto g_pos = displacement_gradient.row(symmetry.positive[i]);
    const auto g_neg = displacement_gradient.row(symmetry.negative[i]);
    independent.row(Eigen::Index(i)) << g_pos(0) - g_neg(0), g_pos(1) + g_neg(1),
        g_pos(2) + g_neg(2);
  }
  for (size_t i = 0; i < symmetry.zero.size(); ++i) {
    const auto g = displacement_gradient.row(symmetry.zero[i]);
    independent.row(Eigen::Index(n_pos + i)) << 0.0f, g(1), g(2);
  }
  return independent;
}

}  // namespace meshinv
