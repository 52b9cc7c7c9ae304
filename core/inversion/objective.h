#pragma once
// The inversion objective (method-reference §5) as one function of the latent code and the camera,
// with its gradient:
//   z → generator → mesh map → MeshMapDecoder → vertices → camera → NDC → renderer → losses
//   L = 10·L_mask + 1·L_pix + 0.04·L_feat + 0.05·L_z (+ 5e-5·L_flat when on), L_feat with VGG
// weights only (InversionOptions::vgg_weights), L_pix with our reverse direction when on
// (chamfer_terms.h). The ablation baselines of LossOptions (soft IoU and L1 of the soft
// silhouette, L1 of the render) are added when enabled, in place of or next to the Chamfer
// terms; the soft silhouette is rendered only when a silhouette term is on.
// The backward pass runs the chain the other way through each piece's vector–Jacobian product.
// Build once per model (it keeps the renderer's and the generator's buffers); set_target() once
// per photo.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/inversion/chamfer_terms.h"
#include "core/inversion/inversion_options.h"
#include "core/inversion/loss_terms.h"
#include "core/inversion/phase_profile.h"
#include "core/inversion/prepare_photo.h"
#include "core/loss/smoothness.h"
#include "core/prior/generator.h"
#include "core/render/renderer.h"
#include "geometry/camera.h"
#include "geometry/mesh_map_decoder.h"

namespace meshinv::inversion {

struct ObjectiveValue {
  LossTerms terms;
  bool finite = true;                          // false: vertices, loss or gradient not finite
  Eigen::VectorXf z_gradient;                  // latent_dim: dL/dz
  Eigen::Matrix<float, 7, 1> camera_gradient;  // dL/d[s, tx, ty, qw, qx, qy, qz]
};

class InversionObjective {
 public:
  // `generator` must outlive the objective. Throws meshinv::Error for invalid options, a
  // template whose vertex count does not match the decoder, or a bad VGG weights file (named).
  InversionObjective(prior::Generator& generator, const Mesh& template_mesh,
                     const InversionOptions& options);
  // The photo (pre-processed, at the options' image size) the losses compare against.
  void set_target(const PreparedPhoto& photo);
  // L at (z: 1 × latent_dim, class, camera); with `gradient`, also dL/dz and dL/dcamera.
  // Throws meshinv::Error before set_target() or for a class out of range.
  const ObjectiveValue& evaluate(const nn::Tensor& z, const std::vector<std::int64_t>& classes,
                                 const WeakPerspectiveCamera<float>& camera, bool gradient);
  // The weighted terms that need no texture (the mask terms, latent, smoothness when on) of each
  // code in `z` (N × latent_dim; `classes`: one per code, or none for an unconditional model)
  // under `camera`, from one batched forward of the generator's mesh branch alone: a small
  // fraction of evaluate()'s cost, for screening z candidates (a silhouette term renders, with a
  // placeholder texture: the silhouette does not depend on it). Each `total` is the weighted sum
  // of its terms (no texture term). Leaves vertices() and mesh_map() at the last code, texture()
  // stale. Throws as evaluate().
  std::vector<LossTerms> evaluate_shapes(const nn::Tensor& z,
                                         const std::vector<std::int64_t>& classes,
                                         const WeakPerspectiveCamera<float>& camera);
  // Vertex positions of z (the generator's mesh branch alone), #V by 3.
  MatrixX3fR shape_of(const nn::Tensor& z, const std::vector<std::int64_t>& classes);
  // State of the last evaluate():
  const MatrixX3fR& vertices() const { return vertices_; }
  const PlanarMap& texture() const { return texture_; }
  const PlanarMap& mesh_map() const { return mesh_map_; }
  const render::RenderResult& render_result() const { return renderer_.result(); }
  const MeshArrays& mesh() const { return mesh_; }
  loss::ChamferMask& mask_loss();
  // Time per phase of the evaluate() calls with a gradient (the optimisation iterations) since
  // construction or the last reset (smoothness and latent terms count in the image-loss phase).
  PhaseProfile& profile() { return profile_; }
  // Renders `vertices` with `texture` under `camera` (for pictures, not for the losses).
  const render::RenderResult& render(const MatrixX3fR& vertices, const PlanarMap& texture,
                                     const WeakPerspectiveCamera<float>& camera);

 private:
  void run_generator(const nn::Tensor& z, const std::vector<std::int64_t>& classes);
  // evaluate_shapes()' terms of one code, whose mesh map is in mesh_map_.
  LossTerms shape_terms(const Eigen::VectorXf& code, const WeakPerspectiveCamera<float>& camera);
  // Adds the weighted soft-silhouette terms of the last render to `terms`; with `gradient`, their
  // d/d soft mask into soft_gradient_.
  void add_silhouette_terms(LossTerms& terms, bool gradient);

  prior::Generator& generator_;
  InversionOptions options_;
  MeshArrays mesh_;
  MeshMapDecoder decoder_;
  render::Renderer renderer_;
  std::optional<loss::Smoothness> smoothness_;
  ChamferTerms chamfer_;
  bool silhouette_terms_ = false;  // a term of the soft silhouette is on
  Image target_mask_;              // of set_target()
  PlanarMap texture_, mesh_map_;
  PlanarMap placeholder_texture_;  // what evaluate_shape() renders silhouettes with
  MatrixX3fR vertices_, ndc_, ndc_gradient_;
  Image image_gradient_, soft_gradient_;
  nn::Tensor texture_gradient_, mesh_gradient_, z_gradient_;
  ObjectiveValue value_;
  PhaseProfile profile_;
};

}  // namespace meshinv::inversion
