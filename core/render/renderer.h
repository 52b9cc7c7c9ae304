#pragma once
// A CPU rasterizer with DIB-R semantics (method-reference §4) and analytic gradients.
//
// Forward, for vertices already in NDC (x right, y up, larger z nearer):
// - hard pass: per pixel centre the front-most face (faces with a negative NDC normal z are
//   culled; larger z wins), its 2D barycentrics (no perspective correction), the interpolated
//   wedge UV, and the texture colour sampled bilinearly with circular wrap in u (geometry's
//   sampler); background 0; hard mask;
// - soft silhouette: 1 − Π(1 − exp(−σ·d²)) over the first `soft_max_faces` faces (in index
//   order, back faces included) whose box, grown by `soft_box_expansion`, contains the pixel;
//   d² is the squared NDC distance to the face (0 inside, and then the mask is 1).
// Backward: vector–Jacobian products of the image and the soft mask w.r.t. the 2D vertex
// positions (through the barycentrics and the distances) and of the image w.r.t. the texture.
// Depth gets no gradient and neither does the hard mask, as in the reference.
//
// Faces are binned to tiles and tiles run in parallel (OpenMP, static schedule: the same inputs
// and thread count give bit-identical results). The object keeps its buffers between calls; the
// inversion renders 700 times per photo.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/render/compact_tap.h"
#include "core/render/render_settings.h"
#include "core/render/texture_splats.h"
#include "core/render/tile_bins.h"
#include "core/render/triangle_math.h"
#include "geometry/bilinear.h"
#include "geometry/image_io.h"
#include "geometry/mesh_arrays.h"
#include "geometry/planar_map.h"

namespace meshinv::render {

struct RenderResult {
  Image image;               // height × width × texture channels; 0 where no face
  Image hard_mask;           // height × width × 1, 1 where a front face covers the pixel centre
  Image soft_mask;           // height × width × 1; empty when the settings turn the soft pass off
  std::vector<int> face;     // per pixel: the visible face, or −1
  int degenerate_faces = 0;  // zero-area or non-finite faces, skipped in both passes
};

struct RenderGradient {
  MatrixX3fR ndc;     // #V by 3 gradient w.r.t. the NDC positions; the z column is 0
  PlanarMap texture;  // gradient w.r.t. the texture
};

class Renderer {
 public:
  explicit Renderer(const RenderSettings& settings = RenderSettings());

  // Renders faces `mesh.faces` with wedge UVs `mesh.uvs` / `mesh.face_uvs` at NDC positions
  // `ndc` (#V by 3) with `texture`. `texture` must stay alive and unchanged until backward().
  // Throws meshinv::Error on mismatched sizes.
  const RenderResult& render(const MatrixX3fR& ndc, const MeshArrays& mesh,
                             const PlanarMap& texture);
  // backward() reads the mesh and the texture of the last render: no temporaries.
  const RenderResult& render(const MatrixX3fR&, const MeshArrays&, PlanarMap&&) = delete;
  const RenderResult& render(const MatrixX3fR&, MeshArrays&&, const PlanarMap&) = delete;

  // Gradients of Σ image_gradient·image + Σ soft_mask_gradient·soft_mask for the last render.
  // `soft_mask_gradient` may be null (no silhouette term). Throws meshinv::Error if the sizes
  // differ from the render, if shading was on, or if no render preceded.
  const RenderGradient& backward(const Image& image_gradient, const Image* soft_mask_gradient);

  // The barycentric weights of the visible face at pixel centre (col, row) of the last render,
  // as the hard pass interpolated with them; 0 where no face is visible. (Computed on request:
  // a per-pixel buffer cost 1.5 MB of stores per render that the inversion never reads.)
  Eigen::Vector3f barycentrics(int col, int row) const;

  const RenderSettings& settings() const { return settings_; }
  const RenderResult& result() const { return result_; }

 private:
  struct Face {
    std::array<Eigen::Vector2f, 3> xy;
    std::array<Eigen::Vector2f, 3> uv;
    Eigen::Vector3f z;
    BarycentricPlanes planes;
    TriangleEdges edges;
    PixelBox box;     // pixels whose centres the face's bounding box holds
    float area2 = 0;  // twice the signed NDC area
    float shade = 1;  // Lambert factor when shading is on
    bool usable = false, front = false;
  };
  // One (pixel, face) factor of a soft-mask product, kept by the forward pass for the backward.
  struct SoftTerm {
    std::uint16_t col, row;  // the pixel (a column and row, not an index: no division to undo)
    int face, feature;       // feature and t: what attains the face's boundary distance
    float t, q;              // q = 1 − exp(−σ d²)
  };
  // Per thread: what the image gradient asks of each face's interpolated (u, v), Σ g, Σ g·x,
  // Σ g·y over its pixels (barycentric weights are affine in the pixel position and (u, v) is
  // linear in them, so these moments give the exact vertex gradient once per face instead of
  // once per pixel).
  using UvMoments = Eigen::Matrix<double, 2, 3>;  // row 0: g_u, row 1: g_v; columns: 1, x, y
  struct FaceMoments {
    UvMoments m;
  };

  void prepare_faces(const MatrixX3fR& ndc, const MeshArrays& mesh);
  // Per-thread tile buffers of the forward passes; rows padded by kSpanLanes so that a span
  // starting anywhere in the tile fits.
  struct TileScratch {
    std::vector<float> depth;
    std::vector<int> winner;     // front-most face so far, or −1
    std::vector<int> counts;     // faces the soft pass has visited per pixel
    std::vector<float> outside;  // the soft pass's products Π(1 − exp(−σ d²)) so far
  };

  void hard_pass_tile(int tile, int thread, TileScratch& scratch);
  void soft_pass_tile(int tile, TileScratch& scratch);
  void count_texture_splats_tile(int tile, int thread);
  void hard_backward_tile(int tile, int thread, const Image& image_gradient,
                          std::vector<FaceMoments>& moments);
  void soft_backward_tile(int tile, const Image& soft_gradient,
                          std::vector<Eigen::Vector2f>& xy) const;
  int thread_count() const;
  int tile_slots() const { return settings_.tile_size * settings_.tile_size; }

  RenderSettings settings_;
  const PlanarMap* texture_ = nullptr;
  const MeshArrays* mesh_ = nullptr;
  int vertex_count_ = 0;
  std::vector<Face> faces_;
  std::vector<PixelBox> soft_boxes_;
  TileBins bins_;
  RenderResult result_;
  // Per covered pixel, from the hard pass for the backward, in slots: tile t's covered pixels in
  // row order from slot t · tile_slots(), so that both passes read them as one stream (per-pixel
  // arrays in image order were read 16 pixels per image row, a cache miss per tile row): the
  // pixel, its texture tap and the colour's derivatives w.r.t. the interpolated (u, v),
  // channels × d/du then channels × d/dv.
  std::vector<CompactTap> covered_taps_;
  std::vector<int> covered_pixels_;
  std::vector<float> covered_uv_derivatives_;
  // Per pixel Π(1 − exp(−σ d²)); 0 inside a face. In float, as DIB-R's kernel forms it.
  std::vector<float> soft_outside_;
  std::vector<std::vector<SoftTerm>> tile_soft_terms_;  // per tile, in evaluation order
  // Per tile: the bounding box of its pixels that no front face covers (the only ones the soft
  // pass computes); empty when the tile is fully covered.
  std::vector<PixelBox> tile_uncovered_;
  // Per tile and tile row: first and last uncovered column (first > last: none).
  std::vector<std::pair<int, int>> tile_uncovered_rows_;
  RenderGradient gradient_;
  // Per-thread buffers, kept between calls (new pages are expensive here).
  std::vector<TileScratch> tile_scratch_;
  std::vector<std::vector<FaceMoments>> thread_moments_;
  std::vector<std::vector<Eigen::Vector2f>> thread_xy_gradients_;
  TextureSplats texture_splats_;  // the texture gradient's accumulation
};

}  // namespace meshinv::render
