#pragma once
// The output texture of a reconstruction (issue 19, docs/reconstruction.md "Texture"): the photo
// projected through the final camera onto the final mesh, in the original photo's pixels through
// the crop (any aspect ratio). Each texel of the atlas takes, by weight,
// - seen: the photo's colour, where the texel is front-facing, unoccluded and inside the mask
//   (geometry/texture_projection.h), weighted by the cosine of its viewing angle (grazing views
//   fade out) and feathered towards the border of the seen region;
// - mirrored: where it is not (fully) seen, the photo's colour of its mirror texel (the template
//   is x-symmetric: u → 0.5 − u, method-reference §7 `mirror_tex`), by the mirror's weight;
// - what both leave: the texel's own photo colour where the photo covers it at all (a grazing
//   view, feathered), else the method's own texture, colour-matched to the seen texels
//   (photo_texture_colour.h).
// The weights vary smoothly, so the three sources blend without a seam; texels outside every UV
// triangle take their neighbours' colours. The texture is in the renderer's layout (bilinear.h:
// columns at u = (c + 0.5)/W, rows at v = 1 − r/(H − 1), row 0 the north pole), and mesh.png is
// its image.
#include <optional>
#include <string>

#include "core/reconstruction/photo_texture_colour.h"
#include "geometry/camera.h"
#include "geometry/image.h"
#include "geometry/mesh.h"
#include "geometry/mesh_arrays.h"
#include "geometry/planar_map.h"
#include "geometry/texture_projection.h"

namespace meshinv::reconstruction {

// Where the written texture comes from (--texture).
enum class TextureSource {
  photo,      // the photo where seen, mirrored, colour-matched generated fill (this file)
  generated,  // the method's texture only, at its own size unless --texture-size says otherwise
};
// "photo" or "generated"; throws meshinv::Error listing the choices for another.
TextureSource parse_texture_source(const std::string& text);
const char* texture_source_name(TextureSource source);

inline constexpr int kDefaultPhotoTextureSize = 512;  // issue 19: even, so the mirror is exact
// Viewing-angle cosines: at or below kGrazingCosine (84°) a texel counts as not seen, from
// kFullViewCosine (72.5°) on fully; between, its weight rises smoothly.
inline constexpr float kGrazingCosine = 0.1f;
inline constexpr float kFullViewCosine = 0.3f;
// Width of the feather at the border of the seen region, as a fraction of the texture width
// (2 texels at 512²). Measured on 6 val pictures (input-view PSNR inside both masks): 4 texels
// 27.8 dB, 2 texels 29.6 dB, 1 texel 29.8 dB; 2 keeps a blend across the borders.
inline constexpr float kFeatherFraction = 1.0f / 256;

// The column of texel column `column`'s mirror image in a texture `width` (even) columns wide:
// u = (c + 0.5)/W → 0.5 − u, i.e. (W/2 − 1 − c) mod W; rows are unchanged.
int mirror_texel_column(int column, int width);

// What report.json says of the texture.
struct TextureSummary {
  TextureSource requested = TextureSource::photo;  // --texture
  TextureSource written = TextureSource::photo;    // generated when the photo texture fell back
  int size = 0;                                    // side of mesh.png
  int covered_texels = 0;                          // texels inside some UV triangle
  // Fractions of the covered texels' weight from each source (they sum to 1).
  double seen = 0, mirrored = 0, generated = 1;
  ColourTransfer colour_match;         // applied to the generated texels
  std::optional<std::string> warning;  // why the photo texture fell back
};

struct PhotoTexture {
  PlanarMap texture;  // 3 × size × size in [−1, 1], the renderer's layout
  // size × size × 3 in [0, 1], texture_sources.png: green seen, blue mirrored, red generated
  // (mixed where they blend), black outside every UV triangle.
  Image sources;
  TextureSummary summary;
};

// What the photo texture is built from: the final state of a reconstruction and the photo.
struct PhotoTextureInput {
  const Mesh* template_mesh = nullptr;  // x-symmetric, with wedge UVs (the method's template)
  MatrixX3fR vertices;                  // #V by 3, object space, the template's vertex order
  WeakPerspectiveCamera<float> camera;  // maps the vertices into the NDC that `window` spans
  QuaternionMode quaternion_mode = QuaternionMode::raw;
  const Image* photo = nullptr;          // H × W × ≥3 in [0, 1], the photo as read
  const Image* mask = nullptr;           // H × W × ≥1, foreground > kMaskThreshold
  NdcWindow window;                      // the photo pixels the camera's NDC spans (crop_window)
  const PlanarMap* generated = nullptr;  // the method's texture, 3 × h × w in [−1, 1]
};

// The photo texture at size × size (even, ≥ 2). When no texel is seen (a camera that sees none of
// the mesh, a mask that leaves no visible texel), the generated texture resampled to the size,
// with summary.warning saying why. Throws meshinv::Error for an odd size or a missing input.
PhotoTexture photo_texture(const PhotoTextureInput& input, int size);

// The method's texture resampled texel by texel (the renderer's bilinear lookup at each texel
// centre) to width × height: what the renderer shows of it, at the new size.
PlanarMap resample_texture(const PlanarMap& texture, int width, int height);

}  // namespace meshinv::reconstruction
