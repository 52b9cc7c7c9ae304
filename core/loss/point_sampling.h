#pragma once
// Bilinear lookup of an image or feature map at Chamfer points, as the reference's
// grid_sample_from_vtx does (method-reference §5): grid_sample with align_corners = True and zero
// padding, the point's y flipped back to rows, so NDC (x, y) reads pixel
// ((x + 1)/2·(W − 1), (1 − y)/2·(H − 1)). At mask2proj points this blends neighbouring pixels
// (col·(W − 1)/W is not a pixel index), which is the reference's behaviour. Computed in double.
#include <Eigen/Core>

#include "geometry/image_io.h"
#include "geometry/planar_map.h"

namespace meshinv::loss {

// #P by C samples of `image` (H × W × C) or `map` (C × H × W) at `positions` (#P by 2 NDC).
Eigen::MatrixXd sample_at_points(const Image& image, const Eigen::MatrixX2d& positions);
Eigen::MatrixXd sample_at_points(const PlanarMap& map, const Eigen::MatrixX2d& positions);

// gradient += the adjoint of sample_at_points for the sample gradient `sample_gradient`
// (#P by C); `gradient` has the shape of the sampled image or map.
void sample_at_points_adjoint(const Eigen::MatrixXd& sample_gradient,
                              const Eigen::MatrixX2d& positions, Image& gradient);
void sample_at_points_adjoint(const Eigen::MatrixXd& sample_gradient,
                              const Eigen::MatrixX2d& positions, PlanarMap& gradient);

}  // namespace meshinv::loss
