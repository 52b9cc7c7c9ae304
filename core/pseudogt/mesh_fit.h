#pragma once
// The mesh of a pseudo-ground-truth item (method-reference §7 step 1, without the reconstruction
// network): a mirror-symmetric deformation of the template, the generator's half mesh map
// (3 × 32 × 16 → adjust_poles → symmetrize → 3 × 32 × 32, §1.5, §1.7), fitted to the photo's
// mask under its known camera by Adam on
//   chamfer_mask_weight · L_mask (§5.1) + silhouette_weight · (1 − soft IoU) + smoothness_weight ·
//   L_flat (§5.5).
// The fit runs on the mask cropped and resized as the inversion prepares photos (§9), so that a
// small object still fills the fit's render; the reported IoU is measured at the photo's own size.
// One mesh can be fitted to several views of one object at once (their known cameras), the loss
// then being the mean of the views' mask terms over a random mini-batch of views per Adam step:
// a single silhouette leaves depth and the hidden side free, the views together pin them
// (docs/pseudogt.md, "Per-asset shapes").
#include <cstdint>
#include <vector>

#include "core/render/renderer.h"
#include "geometry/camera.h"
#include "geometry/half_mesh_map_decoder.h"
#include "geometry/image_io.h"
#include "geometry/mesh.h"
#include "geometry/mesh_arrays.h"
#include "geometry/planar_map.h"

namespace meshinv::pseudogt {

// The generator's mesh map size (method-reference §2.1: mesh_resolution 32).
inline constexpr int kMeshMapSize = 32;

// Schedule (docs/pseudogt.md): Adam at `learning_rate` for the first half of the iterations, then
// the rate falls linearly to a tenth, so the last steps settle instead of jittering around the
// silhouette; the Chamfer term pulls the whole mesh into the mask early, the soft IoU then fits
// the outline.
struct MeshFitOptions {
  int iterations = 150;
  int fit_size = 128;               // crop size the fit renders at
  float learning_rate = 0.01f;      // Adam, on the half mesh map coefficients
  double chamfer_mask_weight = 10;  // method-reference §5.1 weight
  // The Chamfer weight falls over the second half to this fraction of itself: it pulls the mesh
  // into the mask from afar, but its optimum bunches vertices at the outline (mask pixels far
  // from any vertex pull one towards them), so the soft IoU decides the final outline.
  double chamfer_mask_final_fraction = 0.05;
  double silhouette_weight = 1;  // soft IoU loss (core/loss silhouette baselines)
  double smoothness_weight =
      0.005;  // normal-consistency regulariser, §5.5 (0.05 flattens the sphere)
  // Several views: views drawn (without replacement) per Adam step; all of them when there are
  // no more. The draw is seeded, so a fit is reproducible.
  int views_per_step = 8;
  std::uint64_t seed = 1;
  QuaternionMode quaternion_mode = QuaternionMode::raw;
  int threads = 1;  // renderer and Chamfer threads (callers run items in parallel)
};

// One photo's part in a fit, checked and prepared by MeshFitter::prepare_view.
struct FitView {
  Image mask;                                // photo size × 1, binary (> kMaskThreshold)
  WeakPerspectiveCamera<float> camera;       // the photo's NDC
  WeakPerspectiveCamera<float> crop_camera;  // the fit crop's NDC
  Image target;                              // fit_size² × 1, binary: the crop of `mask`
};

struct MeshFit {
  PlanarMap mesh_map;   // 3 × 32 × 32 full map (what GeneratorOutput::mesh_map holds)
  MatrixX3fR vertices;  // #V by 3, the decoded template
  std::vector<double> view_mask_ious;  // per view: hard render at the photo's size vs its mask
  double mask_iou = 0;                 // mean of view_mask_ious
  std::vector<double> losses;          // total loss per iteration (on that step's views)
};

// Keeps the template's decoder, renderer and buffers for many photos.
class MeshFitter {
 public:
  // `template_mesh`: the ConvMesh template sphere (16 or 31 rings).
  MeshFitter(const Mesh& template_mesh, const MeshFitOptions& options);

  // Fits the mesh to `mask` (H × W × ≥1, foreground > 0.5) seen by `camera` (the photo's NDC).
  // Throws meshinv::Error as prepare_view does.
  MeshFit fit(const Image& mask, const WeakPerspectiveCamera<float>& camera);
  // Fits one mesh to every view (at least one) under its camera.
  MeshFit fit(const std::vector<FitView>& views);

  // Throws meshinv::Error for an empty or full mask, a non-square photo, or a camera under which
  // the template does not reach the image.
  FitView prepare_view(const Image& mask, const WeakPerspectiveCamera<float>& camera) const;

  // Vertices of a half mesh map (3 × 32 × 16): adjust_poles, symmetrize, decode.
  MatrixX3fR vertices_of_half_map(const PlanarMap& half_map, PlanarMap* full_map = nullptr) const;

  const MeshArrays& mesh() const { return mesh_; }
  const MeshFitOptions& options() const { return options_; }

 private:
  MeshFitOptions options_;
  Mesh template_;
  MeshArrays mesh_;
  HalfMeshMapDecoder decoder_;
};

}  // namespace meshinv::pseudogt
