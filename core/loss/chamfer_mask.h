#pragma once
// The Chamfer mask loss (method-reference §5.1): between the NDC xy of *all* projected vertices
// (occluded ones included) and *all* target-mask pixels at mask2proj positions (not subsampled),
// squared distances, both directions:
//   L_mask = mean_i min_j |P_i − Q_j|² + mean_j min_i |P_i − Q_j|²   (in double).
#include <Eigen/Core>
#include <string>

#include "core/loss/nearest_match.h"
#include "geometry/image_io.h"
#include "geometry/mesh_arrays.h"

namespace meshinv::loss {

struct ChamferMaskValue {
  double value = 0;
  MatrixX3fR gradient;  // #V by 3: d L_mask / d NDC positions; the z column is 0
  std::string warning;  // set when the target mask or the vertex set is empty
};

// Built once per photo (the target-mask points are fixed); evaluate() once per render.
class ChamferMask {
 public:
  // `threads` 0: OpenMP's default.
  explicit ChamferMask(const Image& target_mask, int threads = 0);

  // L_mask of the vertices' NDC positions `ndc` (#V by 3; z is ignored). Throws meshinv::Error
  // naming the vertex when a position is not finite.
  const ChamferMaskValue& evaluate(const MatrixX3fR& ndc);

  const Eigen::MatrixX2d& target() const { return target_; }  // #Q by 2

 private:
  Eigen::MatrixX2d target_, vertices_;
  NearestMatcher matcher_;
  Matches to_vertex_, to_target_;
  ChamferMaskValue result_;
};

}  // namespace meshinv::loss
