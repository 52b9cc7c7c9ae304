#pragma once
// Settings of the DIB-R-style renderer, with the reference's defaults (method-reference §4).
#include <Eigen/Core>

namespace meshinv::render {

// kaolin's linear_rasterizer defaults used by ConvMesh and MeshInversion (method-reference §4).
inline constexpr float kSoftSharpness = 7000.0f;  // σ in exp(−σ·d²) ("delta" = σ⁻¹ in kaolin)
inline constexpr float kSoftBoxExpansion = 0.02f;  // NDC margin around each face's bounding box
inline constexpr int kSoftMaxFaces = 30;           // "knum": faces per pixel in the soft pass
inline constexpr float kInitialDepth = -1000.0f;   // depth buffer start; larger z wins

// Flat Lambert shading with one directional light, for dataset rendering only (the inversion
// renders raw texture colour, as the reference does). Directions are in NDC (z towards viewer).
struct LambertShading {
  Eigen::Vector3f light_direction = Eigen::Vector3f(0.3f, 0.5f, 1.0f).normalized();
  float ambient = 0.35f;  // shade = ambient + (1 − ambient) · max(0, n·l)
  // The texture value of black: shading scales the colour towards it, colour = black + (texture −
  // black) · shade. −1 for the network's [−1, 1] textures (geometry/texture_image.h), 0 for [0, 1].
  float black = -1.0f;
};

struct RenderSettings {
  int width = 256, height = 256;
  bool soft_silhouette = true;  // compute the soft mask (needed for its gradient)
  float soft_sharpness = kSoftSharpness;
  float soft_box_expansion = kSoftBoxExpansion;
  int soft_max_faces = kSoftMaxFaces;
  bool shading = false;  // apply `lambert`; forward only
  LambertShading lambert;
  int threads = 0;     // 0: OpenMP's default
  int tile_size = 16;  // pixels per tile side for face binning
};

}  // namespace meshinv::render
