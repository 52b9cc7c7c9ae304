#pragma once
// The reference's texel visibility (method-reference §7 step 2): render the mesh with a texture
// that requires a gradient, take ∂(Σ rendered RGB)/∂texture, resize it bilinearly to the output
// texture size, and call a texel visible where it is > 0 in any channel. A texel is thus visible
// when some pixel centre's bilinear lookup touches it with a non-zero weight.
#include <vector>

#include "geometry/mesh_arrays.h"

namespace meshinv::pseudogt {

// ConvMesh renders the pseudo-GT forward pass at max(1024, 2·512) (method-reference §4).
inline constexpr int kGradientVisibilityRenderSize = 1024;

struct GradientVisibilityOptions {
  int render_size = kGradientVisibilityRenderSize;
  int gradient_texture_size = 0;  // texture the gradient is taken for; 0: the output size
  int threads = 1;
};

// Per texel of a width × height texture (row-major, the renderer's texel grid): 1 where visible.
// `ndc` #V by 3 positions of `mesh` (with its wedge UVs). Throws meshinv::Error for sizes below 2.
std::vector<unsigned char> gradient_visibility(const MatrixX3fR& ndc, const MeshArrays& mesh,
                                               int width, int height,
                                               const GradientVisibilityOptions& options = {});

// torch.nn.functional.interpolate(mode='bilinear', align_corners=False) of a one-channel
// height × width map to out_height × out_width (row-major).
std::vector<float> resize_bilinear(const std::vector<float>& map, int width, int height,
                                   int out_width, int out_height);

}  // namespace meshinv::pseudogt
