#pragma once
// The inversion objective without a prior (the paper's no-prior baseline): the same losses as
// InversionObjective (method-reference §5: 10·L_mask + 1·L_pix, with its reverse direction and
// 0.04·L_feat when on, + w·L_flat when smoothness is on, + w·(1 − soft IoU) when the silhouette
// term is on; no latent term, there is no z) as a
// function of the parameters a generator would output:
//   half mesh map 3 × 32 × 16 → adjust_poles → symmetrize → MeshMapDecoder → vertices (§1.5, §1.7)
//   texture logits 3 × T × T/2 → tanh → symmetrize → texture 3 × T × T in [−1, 1] (§1.7, §2.1:
//     the generator's texture head ends in tanh; the same squashing keeps colours in range)
//   vertices → weak-perspective camera → NDC → renderer → losses,
// with the gradient w.r.t. both maps and the camera through each piece's vector–Jacobian product.
// Build once per template and texture size (it keeps the renderer's buffers); set_target() once
// per photo. The shape refinement of the GAN inversion (shape_refinement.h) evaluates it with a
// fixed texture (evaluate_with_texture) on the generator's mesh map plus a residual.
#include <Eigen/Core>
#include <optional>

#include "core/inversion/chamfer_terms.h"
#include "core/inversion/inversion_options.h"
#include "core/inversion/loss_terms.h"
#include "core/inversion/prepare_photo.h"
#include "core/loss/smoothness.h"
#include "core/render/renderer.h"
#include "geometry/camera.h"
#include "geometry/half_mesh_map_decoder.h"

namespace meshinv::inversion {

// The generator's mesh map side (method-reference §2.1: mesh_resolution 32).
inline constexpr int kDirectMeshMapSize = 32;

struct DirectObjectiveValue {
  LossTerms terms;                             // latent stays 0
  bool finite = true;                          // false: vertices, loss or gradient not finite
  PlanarMap shape_gradient;                    // 3 × 32 × 16: dL / d half mesh map
  PlanarMap texture_gradient;                  // 3 × T × T/2: dL / d texture logits (0 for a
                                               // fixed texture)
  Eigen::Matrix<float, 7, 1> camera_gradient;  // dL/d[s, tx, ty, qw, qx, qy, qz]
};

// The full texture (3 × T × T, in [−1, 1]) of half-texture logits (3 × T × T/2):
// symmetrize(tanh(logits)).
PlanarMap texture_of_logits(const PlanarMap& logits);

class DirectObjective {
 public:
  // `template_mesh`: the ConvMesh sphere (16 or 31 rings); `texture_resolution` T: the full
  // texture's side, a multiple of 4; `mesh_map_size`: the full mesh map's side (the half map is
  // size × size/2). Throws meshinv::Error for invalid options or sizes.
  DirectObjective(const Mesh& template_mesh, int texture_resolution,
                  const InversionOptions& options, int mesh_map_size = kDirectMeshMapSize);
  // The photo (pre-processed, at the options' image size) the losses compare against.
  void set_target(const PreparedPhoto& photo);
  // L at (half mesh map, texture logits, camera); with `gradient`, also its gradients. Throws
  // meshinv::Error before set_target() or for maps of the wrong shape.
  const DirectObjectiveValue& evaluate(const PlanarMap& half_mesh_map,
                                       const PlanarMap& texture_logits,
                                       const WeakPerspectiveCamera<float>& camera, bool gradient);
  // The same with a fixed full texture (3 × T × T in [−1, 1]) in place of the logits: the
  // gradient is w.r.t. the half mesh map and the camera only. Throws as evaluate().
  const DirectObjectiveValue& evaluate_with_texture(const PlanarMap& half_mesh_map,
                                                    const PlanarMap& texture,
                                                    const WeakPerspectiveCamera<float>& camera,
                                                    bool gradient);
  // State of the last evaluate():
  const MatrixX3fR& vertices() const { return vertices_; }
  const PlanarMap& texture() const { return texture_; }    // full, 3 × T × T
  const PlanarMap& mesh_map() const { return mesh_map_; }  // full, 3 × size × size
  const render::RenderResult& render_result() const { return renderer_.result(); }
  const MeshArrays& mesh() const { return mesh_; }
  const HalfMeshMapDecoder& decoder() const { return decoder_; }
  int texture_resolution() const { return texture_resolution_; }
  loss::ChamferMask& mask_loss();
  // Renders `vertices` with `texture` under `camera` (for pictures, not for the losses).
  const render::RenderResult& render(const MatrixX3fR& vertices, const PlanarMap& texture,
                                     const WeakPerspectiveCamera<float>& camera);

 private:
  // evaluate() once texture_ is set; `texture_logits`: null for a fixed texture.
  const DirectObjectiveValue& evaluate_shape_and_texture(const PlanarMap& half_mesh_map,
                                                         const PlanarMap* texture_logits,
                                                         const WeakPerspectiveCamera<float>& camera,
                                                         bool gradient);

  InversionOptions options_;
  int texture_resolution_;
  MeshArrays mesh_;
  HalfMeshMapDecoder decoder_;
  render::Renderer renderer_;
  std::optional<loss::Smoothness> smoothness_;
  ChamferTerms chamfer_;
  PlanarMap texture_, mesh_map_;
  MatrixX3fR vertices_, ndc_, ndc_gradient_;
  Image target_mask_;  // of set_target()
  Image image_gradient_, soft_gradient_;
  DirectObjectiveValue value_;
};

}  // namespace meshinv::inversion
