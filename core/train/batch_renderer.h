#pragma once
// The generated batch as images and meshes for the generator's losses (method-reference §2.3,
// §5.5, §7): each sample's mesh map → vertices (MeshMapDecoder) → NDC under its training camera →
// a DIB-R render of its texture (raw colour, background 0, as MeshInversion's PatchGAN input),
// and the flatness loss of its vertices; with the adjoints back to the texture and mesh map.
// One Renderer per sample keeps what its backward needs.
#include <vector>

#include "core/loss/smoothness.h"
#include "core/nn/tensor.h"
#include "core/render/renderer.h"
#include "geometry/camera.h"
#include "geometry/mesh_map_decoder.h"

namespace meshinv::train {

class BatchRenderer {
 public:
  // `image_size`² renders of `template_mesh` driven by `mesh_resolution`² mesh maps.
  BatchRenderer(const Mesh& template_mesh, int mesh_resolution, int image_size);

  // textures: N × 3 × T × T, mesh_maps: N × 3 × M × M, one camera per sample → N × 3 × S × S.
  // The textures must stay alive and unchanged until backward().
  const nn::Tensor& render(const nn::Tensor& textures, const nn::Tensor& mesh_maps,
                           const std::vector<WeakPerspectiveCamera<float>>& cameras);
  // For dL/dimages: writes dL/dtextures and dL/dmesh_maps (depth gets no gradient, §4).
  void backward(const nn::Tensor& image_gradient, nn::Tensor& texture_gradient,
                nn::Tensor& mesh_gradient);

  // The mean over a batch of `batch_samples` samples of L_flat (method-reference §5.5) of the
  // mesh maps' vertices (the mesh maps: some or all of the batch, as one rank's share holds);
  // adds weight · dL/dmesh_maps into *mesh_gradient when given (shaped like mesh_maps).
  double flatness(const nn::Tensor& mesh_maps, float weight, int batch_samples,
                  nn::Tensor* mesh_gradient) const;

  int image_size() const { return image_size_; }

 private:
  int image_size_;
  MeshArrays mesh_;
  MeshMapDecoder decoder_;
  loss::Smoothness smoothness_;
  std::vector<render::Renderer> renderers_;
  std::vector<PlanarMap> textures_;
  std::vector<MatrixX3fR> vertices_;
  std::vector<WeakPerspectiveCamera<float>> cameras_;
  nn::Tensor images_;
};

}  // namespace meshinv::train
