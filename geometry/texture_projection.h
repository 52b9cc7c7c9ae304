#pragma once
// A photo projected onto a mesh's texture atlas: the partial texture that a camera sees.
//
// For each texel centre inside a face's UV triangle, its 3D surface point (uv_atlas.h) is
// projected by the weak-perspective camera; it takes the photo's colour there (bilinear, mask
// weighted so that background never bleeds in) when
// - its face is front-facing (NDC normal z > 0: the renderer culls the others, method-reference
//   §4),
// - nothing lies in front of it along the view ray (Embree, surface_visibility.h), and
// - the photo position is inside the image and the mask (bilinear mask ≥ 0.5).
// All other texels get alpha 0 and colour 0. Works for any mesh with wedge UVs (the template, a
// user's mesh in MeshLab). The header keeps to C++14 for the MeshLab plugin's facade.
#include <memory>
#include <vector>

#include "geometry/camera.h"
#include "geometry/embree_scene.h"
#include "geometry/image.h"
#include "geometry/mesh.h"
#include "geometry/mesh_arrays.h"
#include "geometry/ndc_window.h"
#include "geometry/surface_visibility.h"
#include "geometry/uv_atlas.h"

namespace meshinv {

struct TextureProjectionOptions {
  int width = 512, height = 512;  // texture size (512² default, 128² for small models)
  TexelRows rows = TexelRows::pixel_centers;  // corner_aligned for the generator's layout
  float relative_tolerance = kVisibilityRelativeTolerance;  // of the NDC bounds' diagonal
  QuaternionMode quaternion_mode = QuaternionMode::raw;
};

struct ProjectedTexture {
  Image texture;  // height × width × 4: RGB in [0, 1] from the photo, A = 1 filled, 0 not
  // Per texel (row-major): 1 where a surface point of the texel is front-facing and unoccluded,
  // whatever the mask says (the geometric visibility, compared with the renderer's gradient).
  std::vector<unsigned char> visible;
  // Per texel: the cosine of the viewing angle (the unit NDC normal's z) of the surface's smooth
  // normal (area-weighted vertex normals, interpolated) where the texel is visible, 0 where it is
  // not; small values mark grazing views.
  std::vector<float> facing;
  int covered_texels = 0;  // texels inside some UV triangle
  int visible_texels = 0;  // texels with `visible` set
  int filled_texels = 0;   // visible and inside the image and the mask: alpha 1
  double visible_fraction() const {
    return covered_texels ? double(filled_texels) / covered_texels : 0.0;
  }
};

// Keeps the atlas rasterisation and the Embree scene of one topology, so that projecting many
// photos onto meshes that share it (the template, deformed per photo) only refits the scene.
class TextureProjector {
 public:
  // Throws meshinv::Error when `mesh_with_wedge_uvs` has no wedge UVs or a non-triangle face, or
  // for a texture size below 2 × 2.
  TextureProjector(const Mesh& mesh_with_wedge_uvs, const TextureProjectionOptions& options);

  // Projects `photo` (H × W × ≥1; grey gives grey) through `camera` onto the texture of the mesh
  // with positions `vertices` (#V by 3, the mesh's vertex order) where `mask` (H × W × ≥1,
  // channel 0, foreground > 0.5, image_io.h's kMaskThreshold) allows. Throws meshinv::Error when
  // the sizes disagree or a position is not finite.
  ProjectedTexture project(const MatrixX3fR& vertices, const WeakPerspectiveCamera<float>& camera,
                           const Image& photo, const Image& mask);
  // The same with the camera's NDC spanning `window` of the photo (e.g. the crop of
  // core/inversion/prepare_photo.h), for photos of any aspect ratio. Throws meshinv::Error also
  // for a window of non-positive size.
  ProjectedTexture project(const MatrixX3fR& vertices, const WeakPerspectiveCamera<float>& camera,
                           const Image& photo, const Image& mask, const NdcWindow& window);

  const MeshArrays& mesh() const { return mesh_; }
  const UvAtlasSamples& atlas() const { return atlas_; }
  const TextureProjectionOptions& options() const { return options_; }

 private:
  TextureProjectionOptions options_;
  MeshArrays mesh_;
  UvAtlasSamples atlas_;
  std::unique_ptr<EmbreeScene> scene_;  // NDC positions of the last projection
};

// One-off projection with the mesh's own positions (builds a TextureProjector).
ProjectedTexture project_photo_to_texture(
    const Mesh& mesh_with_wedge_uvs, const WeakPerspectiveCamera<float>& camera, const Image& photo,
    const Image& mask, const TextureProjectionOptions& options = TextureProjectionOptions());

}  // namespace meshinv
