#pragma once
// The shape refined past the prior (ours, issue 19 item 2): after the latent stages, the latent
// code stays fixed and Adam fits a residual r on the generator's HALF mesh map, so that the shape
// is decoded from (half map of z) + r exactly as the generator's own (adjust_poles, symmetrize,
// MeshMapDecoder: method-reference §1.5, §1.7) and stays mirror-symmetric. The camera is
// fine-tuned with it. The objective is the no-prior baseline's (DirectObjective: 10·L_mask +
// 1·L_pix with the generator's texture of z, fixed), + w_flat·L_flat (§5.5) + w_r·mean(r²):
// the smoothness keeps the surface from folding, the residual's size keeps it near the prior.
//
// `ShapeRefiner` keeps its objective (a renderer and buffers) for a batch of photos.
#include <optional>

#include "core/inversion/direct_objective.h"
#include "core/inversion/inversion_options.h"
#include "core/inversion/inverter.h"
#include "geometry/symmetry.h"

namespace meshinv::inversion {

// The refinement's objective of a residual r on a base half mesh map (3 × size × size/2):
// DirectObjective at (base + r, the fixed texture, camera) + w_r·mean(r²), its gradient w.r.t. r
// and the camera. `options`: as ShapeRefiner's.
class RefinementObjective {
 public:
  RefinementObjective(const Mesh& template_mesh, int mesh_map_size, int texture_resolution,
                      const InversionOptions& options);
  void set_target(const PreparedPhoto& photo) { objective_.set_target(photo); }
  // terms.residual = mean(r²); shape_gradient = dL/dr. Throws as DirectObjective::evaluate.
  const DirectObjectiveValue& evaluate(const PlanarMap& base, const PlanarMap& residual,
                                       const PlanarMap& texture,
                                       const WeakPerspectiveCamera<float>& camera, bool gradient);
  DirectObjective& direct() { return objective_; }
  const InversionOptions& options() const { return options_; }

 private:
  InversionOptions options_;  // latent off, the refinement's smoothness weight
  DirectObjective objective_;
  PlanarMap half_map_;
  DirectObjectiveValue value_;
};

class ShapeRefiner {
 public:
  // `template_mesh`: the inverter's; `mesh_map_size`, `texture_resolution`: the generator's full
  // map sides. `options`: the inversion's (image size, losses' mask and pixel terms, camera
  // fine-tuning, quaternion mode, seed, threads) and its refinement settings. Throws
  // meshinv::Error for invalid options or sizes.
  ShapeRefiner(const Mesh& template_mesh, int mesh_map_size, int texture_resolution,
               const InversionOptions& options);
  // Refines the final state of the latent stages in `result` (its mesh map, texture, camera and
  // input photo): appends the refinement's StageLog to result.stages, sets result.refinement and
  // replaces the final state (losses, camera, vertices, mesh map, render, mask IoU) by the
  // refined one; mirror folds left in the refined shape are put back (mirror_fold.h). Does
  // nothing for 0 iterations. When the objective is not finite at the start, the result is kept
  // with a warning.
  void refine(InversionResult& result, const ProgressCallback& progress = {});

 private:
  RefinementObjective objective_;
  MirrorSymmetry symmetry_;
};

// What the residual term adds: w·mean(r²) over the residual's coefficients, its gradient
// 2w·r/n added to `gradient` (same shape as `residual`).
double add_residual_term(const PlanarMap& residual, double weight, PlanarMap& gradient);

}  // namespace meshinv::inversion
