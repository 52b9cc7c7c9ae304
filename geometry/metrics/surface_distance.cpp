#include "geometry/metrics/surface_distance.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <vector>

#include "geometry/error.h"

namespace meshinv::metrics {
namespace {

// Distances need no exact predicates: plain double arithmetic.
using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, std::vector<Triangle>::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Point point(const MatrixX3fR& vertices, int v) {
  return {double(vertices(v, 0)), double(vertices(v, 1)), double(vertices(v, 2))};
}

}  // namespace

struct SurfaceDistance::Tree {
  std::vector<Triangle> triangles;
  metrics::Tree tree;
};

SurfaceDistance::SurfaceDistance(const MatrixX3fR& vertices, const MatrixX3iR& faces)
    : tree_(std::make_unique<Tree>()) {
  for (Eigen::Index f = 0; f < faces.rows(); ++f) {
    const Triangle t(point(vertices, faces(f, 0)), point(vertices, faces(f, 1)),
                     point(vertices, faces(f, 2)));
    if (!t.is_degenerate()) tree_->triangles.push_back(t);
  }
  if (tree_->triangles.empty()) throw Error("the surface has no non-degenerate face");
  tree_->tree.rebuild(tree_->triangles.cbegin(), tree_->triangles.cend());
  tree_->tree.accelerate_distance_queries();
}

SurfaceDistance::~SurfaceDistance() = default;

Eigen::VectorXd SurfaceDistance::squared_distances(const Eigen::MatrixX3d& points) const {
  Eigen::VectorXd result(points.rows());
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    result[i] = tree_->tree.squared_distance(Point(points(i, 0), points(i, 1), points(i, 2)));
  }
  return result;
}

}  // namespace meshinv::metrics
