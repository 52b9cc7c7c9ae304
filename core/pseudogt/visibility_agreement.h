#pragma once
// How the Embree visibility (geometry/texture_projection.h) and the reference's gradient-based
// visibility (gradient_visibility.h) agree on one mesh and camera, texel by texel over the
// texels the UV atlas covers, and where they differ:
// - footprint: gradient-only texels next to an Embree-visible texel. A pixel's bilinear lookup
//   touches the 2 × 2 texels around its UV, so the gradient spreads one texel past the seen area;
// - silhouette: texels seen by only one method whose face is at a grazing angle (|n_z| < 0.25 of
//   the NDC unit normal), where the pixel sampling and the ray tolerance decide differently;
// - other: the rest (sub-pixel faces the renderer's pixel centres miss, ray tolerance at creases).
#include <string>
#include <vector>

#include "geometry/mesh_arrays.h"
#include "geometry/uv_atlas.h"

namespace meshinv::pseudogt {

// A face at a grazing angle: NDC normal z below this fraction of the normal's length.
inline constexpr float kGrazingNormalZ = 0.25f;

struct VisibilityAgreement {
  int covered = 0;  // texels inside the UV atlas
  int both = 0, neither = 0;
  int embree_only = 0, gradient_only = 0;
  int footprint = 0;   // gradient-only texels next to an Embree-visible one
  int silhouette = 0;  // disagreements on grazing faces (and not footprint)
  int other = 0;
  double agreement() const { return covered ? double(both + neither) / covered : 1.0; }
  // Agreement once the bilinear footprint is forgiven (it is the gradient method's definition).
  double agreement_beyond_footprint() const {
    return covered ? double(both + neither + footprint) / covered : 1.0;
  }
  std::string summary() const;  // one line for logs and reports
};

// `embree` and `gradient`: per texel of the atlas' width × height (row-major); `ndc` #V by 3.
VisibilityAgreement compare_visibility(const std::vector<unsigned char>& embree,
                                       const std::vector<unsigned char>& gradient,
                                       const UvAtlasSamples& atlas, const MeshArrays& mesh,
                                       const MatrixX3fR& ndc);

}  // namespace meshinv::pseudogt
