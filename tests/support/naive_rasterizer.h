#pragma once
// A straightforward rasterizer with DIB-R's semantics, written the way DIB-R's CUDA kernel works:
// for every pixel, a loop over every face. It is the reference the binned Renderer is compared
// with in the tests and the baseline it is timed against in bench/. It also reports, per pixel,
// the faces the soft pass used, so that finite-difference tests can tell where the soft mask is
// discontinuous.
#include <vector>

#include "geometry/image_io.h"
#include "geometry/mesh_arrays.h"
#include "geometry/planar_map.h"

namespace meshinv::test {

struct NaiveRender {
  Image image, hard_mask, soft_mask;
  std::vector<int> face;                     // per pixel, −1 where none
  std::vector<std::vector<int>> soft_faces;  // per pixel: faces of the soft product, in order
  std::vector<char> soft_inside;             // per pixel: inside one of them
};

NaiveRender naive_render(const MatrixX3fR& ndc, const MeshArrays& mesh, const PlanarMap& texture,
                         int width, int height, bool keep_soft_faces = false);

}  // namespace meshinv::test
