#pragma once
// Bilinear sampling of UV maps with the reference's conventions (method-reference §1.5, §1.6):
// column u·W − 0.5 with circular wrap in u (pixel centres), row (1 − v)·(H − 1), clamped
// (corner-aligned: v = 1 is row 0). Textures and mesh maps use the same sampler.
#include <vector>

#include "geometry/mesh.h"
#include "geometry/mesh_arrays.h"
#include "geometry/planar_map.h"

namespace meshinv {

// The four texels and weights of one bilinear lookup.
struct BilinearTap {
  int x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  float wx = 0, wy = 0;  // weights of x1 and y1; x0 and y0 get 1 − wx and 1 − wy
};

// Tap of the sample at (u, v) in a map of width × height texels.
BilinearTap bilinear_tap(float u, float v, int width, int height);

// out[c] = map(c, u, v) for every channel.
void sample_bilinear(const PlanarMap& map, const BilinearTap& tap, float* out);

// gradient(c, ·) += adjoint of sample_bilinear for an output gradient g[c].
void sample_bilinear_adjoint(PlanarMap& gradient, const BilinearTap& tap, const float* g);

// d out / d(u, v), per channel: du[c], dv[c] (zero across the row clamp; the wrap is smooth).
void sample_bilinear_uv_derivative(const PlanarMap& map, const BilinearTap& tap, float* du,
                                   float* dv);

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

  int point_count() const { return int(taps_.size()); }

 private:
  void check_map(const PlanarMap& map) const;
  std::vector<BilinearTap> taps_;
  int width_, height_;
};

}  // namespace meshinv
