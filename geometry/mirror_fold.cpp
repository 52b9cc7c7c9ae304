#include "geometry/mirror_fold.h"

#include <string>

#include "geometry/error.h"

namespace meshinv {

int unfold_mirror_plane(const MirrorSymmetry& symmetry, MatrixX3fR& vertices) {
  if (vertices.rows() != symmetry.vertex_count) {
    throw Error("mirror fold: the shape has " + std::to_string(vertices.rows()) +
                " vertices, the symmetry " + std::to_string(symmetry.vertex_count));
  }
  int crossed = 0;
  for (size_t i = 0; i < symmetry.positive.size(); ++i) {
    const int positive = symmetry.positive[i], negative = symmetry.negative[i];
    if (vertices(positive, 0) >= 0) continue;
    vertices(positive, 0) = -vertices(positive, 0);
    vertices(negative, 0) = -vertices(negative, 0);
    ++crossed;
  }
  return crossed;
}

}  // namespace meshinv
