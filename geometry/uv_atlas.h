#pragma once
// The UV atlas of a mesh rasterised at texel centres: for each texel centre inside a face's UV
// triangle, the face and the barycentrics of the centre, from which the texel's 3D surface point
// follows. Works for any mesh with wedge UVs (overlapping charts give a texel several samples).
#include <vector>

#include "geometry/mesh_arrays.h"

namespace meshinv {

// Where texel rows sit in v (columns are always at pixel centres, u = (col + 0.5)/W).
enum class TexelRows {
  // v = 1 − (row + 0.5)/H: image files, OBJ/MeshLab, and the reference's inverse renderer
  // (method-reference §7 step 3).
  pixel_centers,
  // v = 1 − row/(H − 1): how the renderer and the generator's textures are sampled
  // (method-reference §1.6), so a texture filled this way renders back texel for texel.
  corner_aligned,
};

// UV of the centre of texel (col, row) in a width × height texture.
Eigen::Vector2f texel_center_uv(int col, int row, int width, int height, TexelRows rows);

struct UvAtlasSamples {
  int width = 0, height = 0;
  std::vector<int> texel;                     // per sample: row·width + col
  std::vector<int> face;                      // per sample: the face whose UV triangle holds it
  std::vector<Eigen::Vector3f> barycentrics;  // per sample: weights of the face's 3 corners
  int covered_texels = 0;                     // distinct texels with at least one sample
};

// Samples in texel order (row-major; one texel's samples together, by face index). Texel centres
// on a shared UV edge belong to both faces. Zero-area UV triangles and the parts of UV triangles
// outside [0, 1]² are skipped. Throws meshinv::Error for a size below 2 × 2.
UvAtlasSamples rasterize_uv_atlas(const MeshArrays& mesh, int width, int height, TexelRows rows);

// #samples by 3 surface points Σ barycentric·vertex of the samples' faces, for positions
// `vertices` (#V by 3: object space or already projected, the map is affine either way).
MatrixX3fR sample_points(const UvAtlasSamples& samples, const MatrixX3iR& faces,
                         const MatrixX3fR& vertices);

}  // namespace meshinv
