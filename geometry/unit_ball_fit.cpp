#include "geometry/unit_ball_fit.h"

namespace meshinv {

void fit_into_unit_ball(MatrixX3fR& vertices) {
  const Eigen::RowVector3f centre =
      0.5f * (vertices.colwise().minCoeff() + vertices.colwise().maxCoeff());
  vertices.rowwise() -= centre;
  const float radius = vertices.rowwise().norm().maxCoeff();
  if (radius > 0) vertices /= radius;
}

}  // namespace meshinv
