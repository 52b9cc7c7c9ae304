#pragma once
// Unsigned distance from points to a triangle surface (point-to-surface, not point-to-point: the
// distance to the nearest point anywhere on a face, so the result does not depend on how densely
// the other surface is sampled), with CGAL's AABB tree. Building the tree costs about as much as a
// few thousand queries; keep the object for repeated queries against one surface.
#include <Eigen/Core>
#include <memory>

#include "geometry/mesh_arrays.h"

namespace meshinv::metrics {

class SurfaceDistance {
 public:
  // The faces `faces` (#F by 3) of `vertices` (#V by 3); degenerate faces are dropped. Throws
  // meshinv::Error when no face is left.
  SurfaceDistance(const MatrixX3fR& vertices, const MatrixX3iR& faces);
  ~SurfaceDistance();
  SurfaceDistance(const SurfaceDistance&) = delete;
  SurfaceDistance& operator=(const SurfaceDistance&) = delete;

  // Per point of `points` (#P by 3): the squared distance to the surface (#P).
  Eigen::VectorXd squared_distances(const Eigen::MatrixX3d& points) const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

}  // namespace meshinv::metrics
