#include "core/loss/chamfer_mask.h"

#include <cmath>

#include "core/loss/loss_options.h"
#include "core/loss/mask_points.h"
#include "geometry/error.h"

namespace meshinv::loss {

ChamferMask::ChamferMask(const Image& target_mask, int threads)
    : target_(mask_points(target_mask).positions), matcher_(threads) {}

const ChamferMaskValue& ChamferMask::evaluate(const MatrixX3fR& ndc) {
  const Eigen::Index nv = ndc.rows(), nq = target_.rows();
  for (Eigen::Index i = 0; i < nv; ++i) {
    if (!std::isfinite(ndc(i, 0)) || !std::isfinite(ndc(i, 1))) {
      throw Error("Chamfer mask: vertex " + std::to_string(i) + " has a non-finite NDC position");
    }
  }
  ChamferMaskValue& r = result_;
  r.gradient.setZero(nv, 3);
  r.warning.clear();
  if (nv == 0 || nq == 0) {
    r.value = kEmptyInputLoss;
    r.warning = nq == 0 ? "Chamfer mask: the target mask is empty; loss set to 1e4"
                        : "Chamfer mask: there are no vertices; loss set to 1e4";
    return r;
  }
  vertices_ = ndc.leftCols<2>().cast<double>();
  // The target set is the large one (up to H·W points): its points are the rows, split over
  // threads, and the vertices the columns.
  matcher_.match_squared(target_, vertices_, &to_vertex_, &to_target_);

  double vertex_sum = 0, target_sum = 0;
  Eigen::MatrixX2d gradient = Eigen::MatrixX2d::Zero(nv, 2);
  for (Eigen::Index i = 0; i < nv; ++i) {
    vertex_sum += to_target_.cost[size_t(i)];
    const Eigen::Index j = to_target_.index[size_t(i)];
    gradient.row(i) += (2.0 / double(nv)) * (vertices_.row(i) - target_.row(j));
  }
  for (Eigen::Index j = 0; j < nq; ++j) {
    target_sum += to_vertex_.cost[size_t(j)];
    const Eigen::Index i = to_vertex_.index[size_t(j)];
    gradient.row(i) += (2.0 / double(nq)) * (vertices_.row(i) - target_.row(j));
  }
  r.value = vertex_sum / double(nv) + target_sum / double(nq);
  r.gradient.leftCols<2>() = gradient.cast<float>();
  return r;
}

}  // namespace meshinv::loss
