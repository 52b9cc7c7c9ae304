#pragma once
// Sampling UV maps at the template's vertices (method-reference §1.4, §1.5), with the bilinear
// lookup of bilinear.h that textures use too.
#include <vector>

#include "geometry/bilinear.h"
#include "geometry/mesh.h"
#include "geometry/mesh_arrays.h"
#include "geometry/planar_map.h"

namespace meshinv {

// Per-vertex UV used to sample the mesh map (method-reference §1.4): the mean of the vertex's
// corner UVs after wrapping u = 1 to 0. Normal vertices get their own UV, seam vertices u = 0,
// poles u = 0.5. Returns #V by 2.
MatrixX2fR topology_uvs(const Mesh& mesh);

// A fixed set of sample points with precomputed taps (the vertices of a template).
class PointSampler {
 public:
  // `uvs` #P by 2; the map each call sees must have the given width and height.
  PointSampler(const MatrixX2fR& uvs, int width, int height);

  // #P by channels samples of `map`. Throws meshinv::Error on a size mismatch.
  Eigen::MatrixXf sample(const PlanarMap& map) const;
  // Gradient w.r.t. the map (channels × height × width) of `sample` for output gradient
  // `samples_gradient` (#P by channels).
  PlanarMap sample_adjoint(const Eigen::MatrixXf& samples_gradient) const;

 private:
  void check_map(const PlanarMap& map) const;
  std::vector<BilinearTap> taps_;
  int width_, height_;
};

}  // namespace meshinv
