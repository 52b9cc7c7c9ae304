#include "tests/geometry/metrics/metric_meshes.h"

namespace meshinv::test {

MeshArrays unit_cube() {
  MeshArrays cube;
  cube.vertices.resize(8, 3);
  for (int i = 0; i < 8; ++i)
    cube.vertices.row(i) << float(i & 1), float((i >> 1) & 1), float(i >> 2);
  cube.faces.resize(12, 3);
  cube.faces << 0, 2, 1, 1, 2, 3,  // z = 0, facing −z
      4, 5, 6, 5, 7, 6,            // z = 1
      0, 1, 4, 1, 5, 4,            // y = 0
      2, 6, 3, 3, 6, 7,            // y = 1
      0, 4, 2, 2, 4, 6,            // x = 0
      1, 3, 5, 3, 7, 5;            // x = 1
  return cube;
}

}  // namespace meshinv::test
