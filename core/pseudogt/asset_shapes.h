#pragma once
// How close the pseudo-GT meshes (`meshinv pseudogt --shape-metrics`) come to each asset's true
// shape: the template decoded from an item's mesh map (in the dataset camera's object frame, which
// is the asset's canonical frame: the fit used the dataset's camera, so no alignment is needed)
// against the asset's gt_mesh, by Chamfer-L2 and F-score@τ of the surfaces
// (geometry/metrics/surface_chamfer.h, the figures of `meshinv evaluate`), and a picture of both.
// Also how much the asset's partial textures disagree where several of its views see a texel: on
// a wrong shape each view's photo lands in other texels.
// A weak-perspective camera has no depth translation, so there is no depth to align either.
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "geometry/camera.h"
#include "geometry/image_io.h"
#include "geometry/mesh.h"
#include "geometry/mesh_arrays.h"
#include "geometry/metrics/surface_chamfer.h"

namespace meshinv::pseudogt {

// One asset's pseudo-GT items (their mesh_map.npy files) and its ground-truth mesh file.
struct AssetShapes {
  std::string asset;
  std::string gt_mesh;                 // path; empty when the dataset names none
  std::vector<std::string> mesh_maps;  // 3 × 32 × 32 float32 .npy paths
  std::vector<std::string> textures;   // the items' RGBA texture.png paths, same order
};

struct AssetShapeMetrics {
  std::string asset, error;  // error: why there are no figures (no gt_mesh, unreadable file)
  int items = 0, distinct_meshes = 0;
  // Means over the items (items sharing one mesh map count once each).
  double chamfer_l2 = 0;
  std::vector<metrics::FscoreAt> fscores;
  // Over the texels that ≥ 2 items see (alpha > 0.5): the standard deviation of their colour
  // across those items (unbiased, mean of R, G, B; colours in [0, 1]), averaged over the texels.
  double texture_spread = 0;
  long texture_spread_texels = 0;
  // gt_mesh | the first item's mesh | the last item's mesh, each from kShapeViews.
  Image picture;
};

// The mesh shaded grey as `camera` sees it: size² RGBA in [0, 1], alpha = coverage.
Image shaded_mesh_picture(const MeshArrays& mesh, const MatrixX3fR& vertices,
                          const WeakPerspectiveCamera<float>& camera, int size);

// The views of AssetShapeMetrics::picture: (azimuth, elevation) in degrees of
// core/dataset/random_view.h's view_quaternion: the side, an oblique view from above, the front.
inline const std::vector<std::pair<float, float>> kShapeViews = {{0, 0}, {45, 25}, {90, 0}};
inline constexpr float kShapeViewScale = 0.8f;  // the canonical frame's unit half-length fits

// `template_mesh`: the template the maps deform. Never throws for one asset's problem (it goes
// into `error`); runs assets in parallel on `threads` threads.
std::vector<AssetShapeMetrics> compare_asset_shapes(
    const Mesh& template_mesh, const std::vector<AssetShapes>& assets,
    const metrics::SurfaceComparisonOptions& options, int picture_size, int threads);

// Per asset and the mean over the assets with figures.
nlohmann::json asset_shapes_json(const std::vector<AssetShapeMetrics>& shapes);

}  // namespace meshinv::pseudogt
