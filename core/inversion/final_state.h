#pragma once
// The end of an inversion run, shared by the GAN inversion (Inverter) and the no-prior baseline
// (DirectFitter): once the objective's last evaluate() was at the returned state, the result
// takes that state's camera, shape, texture and mesh map, a render of them, and its mask IoU
// against the pre-processed input mask (method-reference §8).
#include "core/inversion/inverter.h"
#include "geometry/mirror_fold.h"

namespace meshinv::inversion {

// `objective`: an InversionObjective or DirectObjective whose last evaluate() was at the final
// state; `camera`: the optimised pose as held (the quaternion raw). Sets result.camera (its
// quaternion normalised when the objective normalises it), vertices, texture, mesh_map,
// rendered_image, rendered_mask, mask_iou, and warns that the feature term is off when asked for
// without weights. With `symmetry`, the shape's folds at the mirror plane are put back before the
// render (unfold_mirror_plane; result.unfolded_mirror_pairs and unfolded_vertices_before record it).
template <class Objective>
void record_final_state(Objective& objective, const WeakPerspectiveCamera<float>& camera,
                        const InversionOptions& options, InversionResult& result,
                        const MirrorSymmetry* symmetry = nullptr) {
  result.camera = camera;
  if (options.quaternion_mode == QuaternionMode::normalized) {
    result.camera.quaternion.normalize();  // the rotation the objective used
  }
  result.vertices = objective.vertices();
  result.unfolded_mirror_pairs = 0;
  result.unfolded_vertices_before.resize(0, 3);
  if (symmetry) {
    MatrixX3fR unfolded = result.vertices;
    result.unfolded_mirror_pairs = unfold_mirror_plane(*symmetry, unfolded);
    if (result.unfolded_mirror_pairs > 0) {
      result.unfolded_vertices_before = std::move(result.vertices);
      result.vertices = std::move(unfolded);
    }
  }
  result.texture = objective.texture();
  result.mesh_map = objective.mesh_map();
  const render::RenderResult& rendered =
      objective.render(result.vertices, result.texture, result.camera);
  result.rendered_image = rendered.image;
  result.rendered_mask = rendered.hard_mask;
  result.mask_iou = mask_iou(result.input.mask, result.rendered_mask);
  if (options.losses.chamfer_texture_feature.enabled && options.vgg_weights.empty()) {
    result.warnings.push_back(
        "the feature-level Chamfer texture term is off: no VGG-19 weights given (--vgg, "
        "converted by tools/convert_vgg.py)");
  }
}

}  // namespace meshinv::inversion
