#pragma once
// Several textures (and flat colours) baked into one texture, with the UVs remapped into it: the
// renderer and the mesh files take one texture per mesh, many real assets have several.
#include <Eigen/Core>
#include <vector>

#include "geometry/image_io.h"

namespace meshinv {

// Faces that share one material: its texture (none for an untextured material, which then shows
// `colour`) and the UVs of their corners. Materials often share one texture, so parts point to
// it (it must outlive the baking).
struct AtlasPart {
  const Image* texture = nullptr;    // RGB(A) in [0, 1]; null: a flat colour
  Eigen::Vector3f colour{1, 1, 1};   // RGB in [0, 1] for untextured materials
  std::vector<Eigen::Vector2f> uvs;  // corner UVs, any range (u, v > 1 tile the texture)
};

struct TextureAtlas {
  Image image;                                    // RGB
  std::vector<std::vector<Eigen::Vector2f>> uvs;  // per part: its corner UVs in `image`
};

// Gutter of replicated texels around each region, so that bilinear lookups near a region's edge
// never reach its neighbour.
inline constexpr int kAtlasGutter = 2;
// Side of the region of a flat-colour part.
inline constexpr int kColourPatchSide = 4;

// Bakes `parts` into one RGB atlas at most `max_side` texels wide and high. A part's region holds
// its texture over the bounding box of its UVs (tiled where the UVs leave [0, 1]), resampled to
// fit; the UVs are mapped affinely into it. Sampling follows the renderer (geometry/bilinear.h):
// column u·W − 0.5 with wrap, row (1 − v)·(H − 1). A single textured part with UVs in [0, 1] is
// returned as it is (no resampling). Throws meshinv::Error if there are no parts.
TextureAtlas bake_texture_atlas(const std::vector<AtlasPart>& parts, int max_side = 2048);

// Colour of `image` at (u, v) with the renderer's bilinear convention, RGB; u and v wrap.
Eigen::Vector3f sample_texture(const Image& image, float u, float v);

}  // namespace meshinv
