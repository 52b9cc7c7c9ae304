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
#include <string>
#include <vector>

#include "core/loss/chamfer_mask.h"
#include "core/pseudogt/mesh_map_file.h"
#include "core/render/renderer.h"
#include "geometry/camera.h"
#include "geometry/error.h"
#include "geometry/half_mesh_map_decoder.h"
#include "geometry/image_io.h"
#include "geometry/mesh.h"
#include "geometry/mesh_arrays.h"
#include "geometry/planar_map.h"

namespace meshinv::pseudogt {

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

// Why MeshFitter::prepare_view refuses a view, so that callers name the file at fault: its mask
// (no silhouette to fit) or its camera (the template off-screen, or a fit that is not finite).
class RefusedView : public Error {
 public:
  enum class Cause { mask, camera };
  RefusedView(Cause at_fault, const std::string& problem) : Error(problem), cause(at_fault) {}
  Cause cause;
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

  // Throws RefusedView for an empty or full mask, or a camera under which the template does not
  // reach the image or the first step of the fit is not finite (a finite but absurd camera, such
  // as scale 1e30, would otherwise turn every view fitted with it into NaN).
  FitView prepare_view(const Image& mask, const WeakPerspectiveCamera<float>& camera) const;

  // Vertices of a half mesh map (3 × 32 × 16): adjust_poles, symmetrize, decode.
  MatrixX3fR vertices_of_half_map(const PlanarMap& half_map, PlanarMap* full_map = nullptr) const;

  const MeshArrays& mesh() const { return mesh_; }
  const MeshFitOptions& options() const { return options_; }

 private:
  // One view's part of an Adam step: its weighted mask terms (before the mean over the step's
  // views) and their gradient on the vertices, scaled by `view_share`.
  struct ViewStep {
    double loss = 0;
    MatrixX3fR vertex_gradient;
  };
  ViewStep view_step(const FitView& view, loss::ChamferMask& chamfer, render::Renderer& renderer,
                     const MatrixX3fR& vertices, double chamfer_weight, float view_share) const;
  // Throws RefusedView (camera) when the view's first step from the template is not finite.
  void check_first_step(const FitView& view) const;

  MeshFitOptions options_;
  Mesh template_;
  MeshArrays mesh_;
  HalfMeshMapDecoder decoder_;
  PlanarMap texture_;  // the renderer needs one; the fit only uses silhouettes
  Image zero_image_gradient_;
};

}  // namespace meshinv::pseudogt
