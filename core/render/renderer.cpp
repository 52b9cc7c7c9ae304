#include "core/render/renderer.h"

#include <omp.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "core/render/span_kernels.h"
#include "geometry/camera.h"
#include "geometry/error.h"
#include "geometry/map_sampling.h"

namespace meshinv::render {
namespace {

// Below this |twice the NDC area| a face is degenerate: its barycentric gradients would blow up.
constexpr float kMinDoubledArea = 1e-12f;
// Soft terms keep their pixel as 16-bit column and row.
constexpr int kMaxImageSide = 1 << 16;

struct TileRect {
  int col0, col1, row0, row1;  // half-open
};

TileRect tile_rect(const TileBins& bins, int tile, int width, int height) {
  const int tx = tile % bins.tiles_x(), ty = tile / bins.tiles_x(), size = bins.tile_size();
  return {tx * size, std::min(width, (tx + 1) * size), ty * size,
          std::min(height, (ty + 1) * size)};
}

// `box` clipped to the tile, inclusive; empty when c0 > c1 or r0 > r1.
struct Span {
  int c0, c1, r0, r1;
};

Span clip(const PixelBox& box, const TileRect& r) {
  return {std::max(box.col_min, r.col0), std::min(box.col_max, r.col1 - 1),
          std::max(box.row_min, r.row0), std::min(box.row_max, r.row1 - 1)};
}

Span clip(const PixelBox& box, const PixelBox& within) {
  return {std::max(box.col_min, within.col_min), std::min(box.col_max, within.col_max),
          std::max(box.row_min, within.row_min), std::min(box.row_max, within.row_max)};
}

}  // namespace

Renderer::Renderer(const RenderSettings& settings) : settings_(settings) {
  if (settings_.width <= 0 || settings_.height <= 0 || settings_.tile_size <= 0 ||
      settings_.width > kMaxImageSide || settings_.height > kMaxImageSide) {
    throw Error("renderer: image size and tile size must be positive, the image at most " +
                std::to_string(kMaxImageSide) + " pixels a side (got " +
                std::to_string(settings_.width) + "x" + std::to_string(settings_.height) + ")");
  }
}

int Renderer::thread_count() const {
  return settings_.threads > 0 ? settings_.threads : omp_get_max_threads();
}

void Renderer::prepare_faces(const MatrixX3fR& ndc, const MeshArrays& mesh) {
  const Eigen::Index n_faces = mesh.faces.rows();
  if (mesh.face_uvs.rows() != n_faces) {
    throw Error("renderer: the mesh has " + std::to_string(n_faces) + " faces but " +
                std::to_string(mesh.face_uvs.rows()) + " rows of wedge UVs");
  }
  if (n_faces > 0 && (mesh.faces.maxCoeff() >= ndc.rows() || mesh.faces.minCoeff() < 0)) {
    throw Error("renderer: a face refers to a vertex outside the " + std::to_string(ndc.rows()) +
                " given positions");
  }
  if (n_faces > 0 &&
      (mesh.face_uvs.maxCoeff() >= mesh.uvs.rows() || mesh.face_uvs.minCoeff() < 0)) {
    throw Error("renderer: a face refers to a UV outside the mesh's " +
                std::to_string(mesh.uvs.rows()) + " UVs");
  }
  faces_.resize(size_t(n_faces));
  soft_boxes_.resize(size_t(n_faces));
  result_.degenerate_faces = 0;
  const float grow = settings_.soft_silhouette ? settings_.soft_box_expansion : 0.0f;
  for (Eigen::Index f = 0; f < n_faces; ++f) {
    Face& face = faces_[size_t(f)];
    bool finite = true;
    for (int k = 0; k < 3; ++k) {
      const auto p = ndc.row(mesh.faces(f, k));
      face.xy[size_t(k)] = Eigen::Vector2f(p(0), p(1));
      face.z[k] = p(2);
      face.uv[size_t(k)] = mesh.uvs.row(mesh.face_uvs(f, k)).transpose();
      finite = finite && p.allFinite();
    }
    face.area2 = finite ? doubled_area(face.xy[0], face.xy[1], face.xy[2]) : 0.0f;
    face.usable = finite && std::abs(face.area2) > kMinDoubledArea;
    face.front = face.usable && face.area2 > 0;
    soft_boxes_[size_t(f)] = PixelBox();
    if (!face.usable) {
      ++result_.degenerate_faces;
      continue;
    }
    face.planes = barycentric_planes(face.xy, face.area2, settings_.width, settings_.height);
    face.edges = triangle_edges(face.xy);
    face.shade = 1.0f;
    if (settings_.shading) {
      Eigen::Vector3f corners[3];
      for (int k = 0; k < 3; ++k) corners[k] = ndc.row(mesh.faces(f, k)).transpose();
      const Eigen::Vector3f n =
          (corners[1] - corners[0]).cross(corners[2] - corners[0]).normalized();
      const LambertShading& l = settings_.lambert;
      face.shade = l.ambient + (1 - l.ambient) * std::max(0.0f, n.dot(l.light_direction));
    }
    const Eigen::Vector2f lo = face.xy[0].cwiseMin(face.xy[1]).cwiseMin(face.xy[2]);
    const Eigen::Vector2f hi = face.xy[0].cwiseMax(face.xy[1]).cwiseMax(face.xy[2]);
    face.box = pixel_box(lo.x(), hi.x(), lo.y(), hi.y(), settings_.width, settings_.height);
    soft_boxes_[size_t(f)] = pixel_box(lo.x() - grow, hi.x() + grow, lo.y() - grow, hi.y() + grow,
                                       settings_.width, settings_.height);
  }
}

const RenderResult& Renderer::render(const MatrixX3fR& ndc, const MeshArrays& mesh,
                                     const PlanarMap& texture) {
  if (texture.channels <= 0 || texture.width <= 0 || texture.height <= 0 ||
      texture.width > kMaxCompactTapTexels || texture.height > kMaxCompactTapTexels) {
    throw Error("renderer: the texture must be non-empty and at most " +
                std::to_string(kMaxCompactTapTexels) + " texels a side (got " +
                std::to_string(texture.channels) + " × " + std::to_string(texture.height) + " × " +
                std::to_string(texture.width) + ")");
  }
  const int w = settings_.width, h = settings_.height;
  prepare_faces(ndc, mesh);
  texture_ = &texture;
  mesh_ = &mesh;
  vertex_count_ = int(ndc.rows());
  bins_.build(soft_boxes_, w, h, settings_.tile_size);
  tile_uncovered_.resize(size_t(bins_.tile_count()));
  tile_uncovered_rows_.resize(size_t(bins_.tile_count()) * size_t(settings_.tile_size));
  tile_soft_terms_.resize(size_t(bins_.tile_count()));

  if (result_.image.width != w || result_.image.height != h ||
      result_.image.channels != texture.channels) {
    result_.image = Image(w, h, texture.channels);
  }
  if (result_.hard_mask.width != w || result_.hard_mask.height != h) {
    result_.hard_mask = Image(w, h, 1);
    result_.face.assign(size_t(w) * size_t(h), -1);
  }
  const size_t slots = size_t(bins_.tile_count()) * size_t(tile_slots());
  covered_taps_.resize(slots);
  covered_pixels_.resize(slots);
  covered_uv_derivatives_.resize(slots * 2 * size_t(texture.channels));
  if (settings_.soft_silhouette &&
      (result_.soft_mask.width != w || result_.soft_mask.height != h)) {
    result_.soft_mask = Image(w, h, 1);
    soft_outside_.assign(size_t(w) * size_t(h), 1.0f);
  }

  // Background first, in one fill: per-pixel or per-tile-row fills cost thousands of memset calls.
  std::fill(result_.image.pixels.begin(), result_.image.pixels.end(), 0.0f);
  const int threads = thread_count();
  tile_scratch_.resize(size_t(threads));
  const size_t tile_pixels = size_t(settings_.tile_size) * size_t(settings_.tile_size + kSpanLanes);
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    TileScratch& scratch = tile_scratch_[size_t(t)];
    scratch.depth.resize(tile_pixels);
    scratch.winner.resize(tile_pixels);
    scratch.counts.resize(tile_pixels);
    scratch.outside.resize(tile_pixels);
    // The backward's texture-gradient sort counts its pixels here, where the taps are made.
#pragma omp single
    texture_splats_.start(texture.height, omp_get_num_threads());
#pragma omp for schedule(static)
    for (int tile = 0; tile < bins_.tile_count(); ++tile) {
      hard_pass_tile(tile, t, scratch);
      if (settings_.soft_silhouette) soft_pass_tile(tile, scratch);
    }
  }
  return result_;
}

Eigen::Vector3f Renderer::barycentrics(int col, int row) const {
  if (col < 0 || row < 0 || col >= settings_.width || row >= settings_.height) {
    throw Error("renderer: pixel (" + std::to_string(col) + ", " + std::to_string(row) +
                ") is outside the " + std::to_string(settings_.width) + "x" +
                std::to_string(settings_.height) + " image");
  }
  const size_t pixel = size_t(row) * size_t(settings_.width) + size_t(col);
  if (pixel >= result_.face.size() || result_.face[pixel] < 0) return Eigen::Vector3f::Zero();
  return faces_[size_t(result_.face[pixel])].planes.at(col, row);
}

void Renderer::hard_pass_tile(int tile, int thread, TileScratch& scratch) {
  const int w = settings_.width, h = settings_.height, size = settings_.tile_size;
  const int stride = size + kSpanLanes;
  const TileRect r = tile_rect(bins_, tile, w, h);
  std::fill(scratch.depth.begin(), scratch.depth.end(), kInitialDepth);
  std::fill(scratch.winner.begin(), scratch.winner.end(), -1);
  for (int i = bins_.begin(tile); i < bins_.end(tile); ++i) {
    const int f = bins_.faces()[size_t(i)];
    const Face& face = faces_[size_t(f)];
    if (!face.front) continue;
    const Span s = clip(face.box, r);
    for (int row = s.r0; row <= s.r1; ++row) {
      for (int col = s.c0; col <= s.c1; col += kSpanLanes) {
        const size_t offset = size_t(row - r.row0) * size_t(stride) + size_t(col - r.col0);
        span_depth_test(face.planes, face.z, f, col, row, std::min(kSpanLanes, s.c1 - col + 1),
                        scratch.depth.data() + offset, scratch.winner.data() + offset);
      }
    }
  }
  const int channels = result_.image.channels;
  PixelBox uncovered{r.col1, r.col0 - 1, r.row1, r.row0 - 1};
  std::pair<int, int>* uncovered_rows = &tile_uncovered_rows_[size_t(tile) * size_t(size)];
  const size_t tile_first_slot = size_t(tile) * size_t(tile_slots());
  size_t slot = tile_first_slot;
  for (int row = r.row0; row < r.row1; ++row) {
    std::pair<int, int>& row_span = uncovered_rows[row - r.row0];
    row_span = {r.col1, r.col0 - 1};
    const int* winner = scratch.winner.data() + size_t(row - r.row0) * size_t(stride);
    for (int col = r.col0; col < r.col1; ++col) {
      const size_t pixel = size_t(row) * size_t(w) + size_t(col);
      const int f = winner[col - r.col0];
      result_.face[pixel] = f;
      result_.hard_mask.pixels[pixel] = f >= 0 ? 1.0f : 0.0f;
      if (f < 0) {
        uncovered.col_min = std::min(uncovered.col_min, col);
        uncovered.col_max = std::max(uncovered.col_max, col);
        uncovered.row_min = std::min(uncovered.row_min, row);
        uncovered.row_max = std::max(uncovered.row_max, row);
        row_span.first = std::min(row_span.first, col);
        row_span.second = std::max(row_span.second, col);
        continue;
      }
      const Face& face = faces_[size_t(f)];
      const Eigen::Vector3f b = face.planes.at(col, row);
      const Eigen::Vector2f uv = b[0] * face.uv[0] + b[1] * face.uv[1] + b[2] * face.uv[2];
      const BilinearTap tap = bilinear_tap(uv.x(), uv.y(), texture_->width, texture_->height);
      covered_taps_[slot] = compact_tap(tap);
      covered_pixels_[slot++] = int(pixel);
      texture_splats_.count(thread, tap.y0);
      // The texels are rarely in cache (the map is larger than L2): ask for them a tile ahead.
      const float* texel =
          texture_->values.data() + Eigen::Index(tap.y0) * texture_->width + tap.x0;
      const Eigen::Index next_row = Eigen::Index(tap.y1 - tap.y0) * texture_->width;
      for (int c = 0; c < channels; ++c, texel += texture_->plane_size()) {
        __builtin_prefetch(texel);
        __builtin_prefetch(texel + next_row);
      }
    }
  }
  // Texture lookups in a loop of their own: with nothing else in flight, the core overlaps
  // more of their cache misses.
  for (size_t k = tile_first_slot; k < slot; ++k) {
    float* colour = &result_.image.pixels[size_t(covered_pixels_[k]) * size_t(channels)];
    float* d_du = &covered_uv_derivatives_[k * 2 * size_t(channels)];
    sample_bilinear_with_derivatives(*texture_, expand_tap(covered_taps_[k]), colour, d_du,
                                     d_du + channels);
    const float shade = faces_[size_t(result_.face[size_t(covered_pixels_[k])])].shade;
    if (shade != 1.0f) {
      const float black = settings_.lambert.black;
      for (int c = 0; c < channels; ++c) colour[c] = black + (colour[c] - black) * shade;
    }
  }
  tile_uncovered_[size_t(tile)] = uncovered;
}

void Renderer::soft_pass_tile(int tile, TileScratch& scratch) {
  const int w = settings_.width, h = settings_.height, size = settings_.tile_size;
  const int stride = size + kSpanLanes;
  const TileRect r = tile_rect(bins_, tile, w, h);
  const PixelBox& uncovered = tile_uncovered_[size_t(tile)];
  if (uncovered.empty()) {  // the soft mask is 1 everywhere: nothing to sum
    for (int row = r.row0; row < r.row1; ++row) {
      std::fill_n(&result_.soft_mask.pixels[size_t(row) * size_t(w) + size_t(r.col0)],
                  r.col1 - r.col0, 1.0f);
    }
    return;
  }
  std::vector<SoftTerm>& terms = tile_soft_terms_[size_t(tile)];
  terms.clear();
  std::fill(scratch.counts.begin(), scratch.counts.end(), 0);
  std::fill(scratch.outside.begin(), scratch.outside.end(), 1.0f);
  const std::pair<int, int>* uncovered_rows = &tile_uncovered_rows_[size_t(tile) * size_t(size)];
  const int max_faces = settings_.soft_max_faces;
  SpanSoftTerms span;
  // Face-major in ascending face order, so that each pixel sees its first soft_max_faces faces.
  for (int i = bins_.begin(tile); i < bins_.end(tile); ++i) {
    const int f = bins_.faces()[size_t(i)];
    const Face& face = faces_[size_t(f)];
    const Span s = clip(soft_boxes_[size_t(f)], uncovered);
    for (int row = s.r0; row <= s.r1; ++row) {
      const std::pair<int, int>& row_span = uncovered_rows[row - r.row0];
      const int c0 = std::max(s.c0, row_span.first), c1 = std::min(s.c1, row_span.second);
      for (int col = c0; col <= c1; col += kSpanLanes) {
        span_soft_terms(face.planes, face.xy, face.edges, settings_.soft_sharpness, col, row, w, h,
                        span);
        // The hard pass's winners are still in the scratch (−1 in its padding columns).
        const size_t offset = size_t(row - r.row0) * size_t(stride) + size_t(col - r.col0);
        int* counts = scratch.counts.data() + offset;
        float* outside = scratch.outside.data() + offset;
        const IntLanes count = load_lanes(counts);
        const IntLanes visits = (kLaneOffsets < float(c1 - col + 1)) &
                                (load_lanes(scratch.winner.data() + offset) < 0) &
                                (count < max_faces);
        store_lanes(count - visits, counts);  // a true lane is −1
        const FloatLanes product = load_lanes(outside), miss = load_lanes(span.miss);
        // Not yet inside a face; inside this one the product becomes 0 (soft mask 1).
        const IntLanes open = visits & (product != 0.0f);
        const IntLanes inside = open & (load_lanes(span.inside) != 0);
        // exp(−σ d²) rounding to 0 leaves no value and no gradient: no term.
        const IntLanes term = open & ~inside & (miss != 1.0f);
        store_lanes(inside ? 0.0f : (term ? product * miss : product), outside);
        for (int l = 0; l < kSpanLanes; ++l) {
          if (!term[l]) continue;
          terms.push_back({std::uint16_t(col + l), std::uint16_t(row), f, span.feature[l],
                           span.t[l], span.miss[l]});
        }
      }
    }
  }
  for (int row = r.row0; row < r.row1; ++row) {
    const size_t first = size_t(row) * size_t(w) + size_t(r.col0);
    const float* outside = scratch.outside.data() + size_t(row - r.row0) * size_t(stride);
    const int* winner = scratch.winner.data() + size_t(row - r.row0) * size_t(stride);
    for (int col = 0; col < r.col1 - r.col0; ++col) {
      soft_outside_[first + size_t(col)] = outside[col];
      result_.soft_mask.pixels[first + size_t(col)] = winner[col] >= 0 ? 1.0f : 1.0f - outside[col];
    }
  }
}

const RenderGradient& Renderer::backward(const Image& image_gradient,
                                         const Image* soft_mask_gradient) {
  const int w = settings_.width, h = settings_.height;
  if (!texture_) throw Error("renderer: backward() before render()");
  if (settings_.shading) {
    throw Error("renderer: shading is for dataset rendering; it has no backward");
  }
  if (image_gradient.width != w || image_gradient.height != h ||
      image_gradient.channels != result_.image.channels) {
    throw Error("renderer: image gradient is " + std::to_string(image_gradient.width) + "x" +
                std::to_string(image_gradient.height) + "x" +
                std::to_string(image_gradient.channels) + ", the render " + std::to_string(w) +
                "x" + std::to_string(h) + "x" + std::to_string(result_.image.channels));
  }
  if (soft_mask_gradient &&
      (!settings_.soft_silhouette || soft_mask_gradient->width != w ||
       soft_mask_gradient->height != h || soft_mask_gradient->channels != 1)) {
    throw Error("renderer: soft mask gradient does not match the render (or the soft pass is off)");
  }
  // The forward's team size: each thread then records the pixels it counted there, in the same
  // order (the same static schedule).
  const int threads = texture_splats_.threads();
  thread_xy_gradients_.resize(size_t(threads));
  thread_moments_.resize(size_t(threads));
  texture_splats_.prepare_gradient(gradient_.texture, texture_->channels, texture_->width);
  int team = threads;
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    std::vector<Eigen::Vector2f>& xy = thread_xy_gradients_[size_t(t)];
    xy.assign(size_t(vertex_count_), Eigen::Vector2f::Zero());
    std::vector<FaceMoments>& moments = thread_moments_[size_t(t)];
    moments.assign(faces_.size(), FaceMoments{UvMoments::Zero()});
#pragma omp single
    {
      // A smaller team than the forward's (called from inside a parallel region): count again.
      team = omp_get_num_threads();
      if (team != threads) texture_splats_.start(texture_->height, team);
    }
    if (team != threads) {
#pragma omp for schedule(static)
      for (int tile = 0; tile < bins_.tile_count(); ++tile) count_texture_splats_tile(tile, t);
    }
#pragma omp single
    texture_splats_.place();
#pragma omp for schedule(static)
    for (int tile = 0; tile < bins_.tile_count(); ++tile) {
      hard_backward_tile(tile, t, image_gradient, moments);
      if (soft_mask_gradient) soft_backward_tile(tile, *soft_mask_gradient, xy);
    }
    texture_splats_.accumulate(t, covered_taps_.data(), covered_pixels_.data(),
                               image_gradient.pixels.data(), gradient_.texture);
#pragma omp barrier
#pragma omp single
    texture_splats_.add_borders(gradient_.texture);
  }
  // Vertex gradients of the image from the per-face moments: the barycentric backward is linear
  // in g_w and affine in the pixel position, so its sum over a face's pixels is its value at the
  // moments (exact, once per face instead of once per pixel).
  std::vector<Eigen::Vector2f>& xy = thread_xy_gradients_[0];
  const Eigen::Vector2f origin(0, 0), unit_x(1, 0), unit_y(0, 1);
  for (size_t f = 0; f < faces_.size(); ++f) {
    UvMoments uv_moments = thread_moments_[0][f].m;
    for (size_t t = 1; t < size_t(team); ++t) uv_moments += thread_moments_[t][f].m;
    if (uv_moments.isZero(0)) continue;
    const Face& face = faces_[f];
    // g_w for weight i is g_u·u_i + g_v·v_i, the same (u_i, v_i) at every pixel of the face.
    Eigen::Matrix<double, 3, 3> m;
    for (int i = 0; i < 3; ++i) {
      m.row(i) =
          face.uv[size_t(i)].x() * uv_moments.row(0) + face.uv[size_t(i)].y() * uv_moments.row(1);
    }
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3f unit = Eigen::Vector3f::Unit(i);
      std::array<Eigen::Vector2f, 3> g0, gx, gy;
      for (auto* g : {&g0, &gx, &gy}) g->fill(Eigen::Vector2f::Zero());
      barycentrics_backward(origin, face.xy, face.area2, unit, g0);
      barycentrics_backward(unit_x, face.xy, face.area2, unit, gx);
      barycentrics_backward(unit_y, face.xy, face.area2, unit, gy);
      for (int j = 0; j < 3; ++j) {
        const Eigen::Vector2d base = g0[size_t(j)].cast<double>();
        const Eigen::Vector2d slope_x = (gx[size_t(j)] - g0[size_t(j)]).cast<double>();
        const Eigen::Vector2d slope_y = (gy[size_t(j)] - g0[size_t(j)]).cast<double>();
        xy[size_t(mesh_->faces(Eigen::Index(f), j))] +=
            (m(i, 0) * base + m(i, 1) * slope_x + m(i, 2) * slope_y).cast<float>();
      }
    }
  }
  gradient_.ndc.setZero(vertex_count_, 3);
  for (size_t t = 0; t < size_t(team); ++t) {
    for (int v = 0; v < vertex_count_; ++v) {
      gradient_.ndc(v, 0) += thread_xy_gradients_[t][size_t(v)].x();
      gradient_.ndc(v, 1) += thread_xy_gradients_[t][size_t(v)].y();
    }
  }
  return gradient_;
}

void Renderer::count_texture_splats_tile(int tile, int thread) {
  const int w = settings_.width, h = settings_.height;
  const TileRect r = tile_rect(bins_, tile, w, h);
  size_t slot = size_t(tile) * size_t(tile_slots());
  for (int row = r.row0; row < r.row1; ++row) {
    for (int col = r.col0; col < r.col1; ++col) {
      const size_t pixel = size_t(row) * size_t(w) + size_t(col);
      if (result_.face[pixel] >= 0) texture_splats_.count(thread, covered_taps_[slot++].y0);
    }
  }
}

void Renderer::hard_backward_tile(int tile, int thread, const Image& image_gradient,
                                  std::vector<FaceMoments>& moments) {
  const int w = settings_.width, h = settings_.height, channels = result_.image.channels;
  const TileRect r = tile_rect(bins_, tile, w, h);
  // Moments of the run of consecutive pixels of one face, kept in registers: added to the face's
  // moments in memory per pixel they formed a chain of dependent loads and stores.
  int run_face = -1;
  UvMoments run = UvMoments::Zero();
  const auto flush = [&] {
    if (run_face >= 0) moments[size_t(run_face)].m += run;
    run.setZero();
  };
  size_t slot = size_t(tile) * size_t(tile_slots());
  for (int row = r.row0; row < r.row1; ++row) {
    const double y = pixel_center_ndc(0, row, w, h).y();
    for (int col = r.col0; col < r.col1; ++col) {
      const size_t pixel = size_t(row) * size_t(w) + size_t(col);
      const int f = result_.face[pixel];
      if (f < 0) continue;
      const float* g = &image_gradient.pixels[pixel * size_t(channels)];
      texture_splats_.record(thread, covered_taps_[slot].y0, int(slot));
      const float* d_du = &covered_uv_derivatives_[slot++ * 2 * size_t(channels)];
      float g_u = 0, g_v = 0;
      for (int c = 0; c < channels; ++c) {
        g_u += g[c] * d_du[c];
        g_v += g[c] * d_du[channels + c];
      }
      if (f != run_face) {
        flush();
        run_face = f;
      }
      const double x = pixel_center_ndc(col, row, w, h).x();
      run.col(0) += Eigen::Vector2d(g_u, g_v);
      run.col(1) += x * Eigen::Vector2d(g_u, g_v);
      run.col(2) += y * Eigen::Vector2d(g_u, g_v);
    }
  }
  flush();
}

void Renderer::soft_backward_tile(int tile, const Image& soft_gradient,
                                  std::vector<Eigen::Vector2f>& xy) const {
  if (tile_uncovered_[size_t(tile)].empty()) return;  // soft mask 1: no gradient
  const int w = settings_.width, h = settings_.height;
  const double sigma = settings_.soft_sharpness;
  for (const SoftTerm& term : tile_soft_terms_[size_t(tile)]) {
    const size_t pixel = size_t(term.row) * size_t(w) + size_t(term.col);
    const float outside = soft_outside_[pixel];
    const float g = soft_gradient.pixels[pixel];
    if (outside == 0.0 || g == 0) continue;  // inside a face: mask 1, no gradient
    // soft = 1 − Π q_j, so d soft / d d²_k = −σ·exp(−σ d²_k)·Π_{j≠k} q_j (every q > 0 here).
    const float g_d2 = float(-double(g) * sigma * (1.0 - term.q) * (outside / term.q));
    const Face& face = faces_[size_t(term.face)];
    const BoundaryFoot foot = boundary_foot(term.feature, term.t);
    const Vec2 r = pixel_center_ndc(term.col, term.row, w, h) -
                   (foot.weight[0] * face.xy[size_t(foot.corner[0])] +
                    foot.weight[1] * face.xy[size_t(foot.corner[1])]);
    for (int k = 0; k < 2; ++k) {
      xy[size_t(mesh_->faces(term.face, foot.corner[k]))] += (-2.0f * g_d2 * foot.weight[k]) * r;
    }
  }
}

}  // namespace meshinv::render
