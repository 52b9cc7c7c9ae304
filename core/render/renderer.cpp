#include "core/render/renderer.h"

#include <omp.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "core/render/triangle_math.h"
#include "geometry/camera.h"
#include "geometry/error.h"
#include "geometry/map_sampling.h"

namespace meshinv::render {
namespace {

// Below this |twice the NDC area| a face is degenerate: its barycentric gradients would blow up.
constexpr float kMinDoubledArea = 1e-12f;

struct TileRect {
  int col0, col1, row0, row1;  // half-open
};

TileRect tile_rect(const TileBins& bins, int tile, int width, int height) {
  const int tx = tile % bins.tiles_x(), ty = tile / bins.tiles_x(), size = bins.tile_size();
  return {tx * size, std::min(width, (tx + 1) * size), ty * size,
          std::min(height, (ty + 1) * size)};
}

bool contains(const PixelBox& box, int col, int row) {
  return col >= box.col_min && col <= box.col_max && row >= box.row_min && row <= box.row_max;
}

}  // namespace

Renderer::Renderer(const RenderSettings& settings) : settings_(settings) {
  if (settings_.width <= 0 || settings_.height <= 0 || settings_.tile_size <= 0) {
    throw Error("renderer: image size and tile size must be positive (got " +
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
    if (settings_.shading) {
      Eigen::Vector3f corners[3];
      for (int k = 0; k < 3; ++k) corners[k] = ndc.row(mesh.faces(f, k)).transpose();
      const Eigen::Vector3f n =
          (corners[1] - corners[0]).cross(corners[2] - corners[0]).normalized();
      const LambertShading& l = settings_.lambert;
      face.shade = l.ambient + (1 - l.ambient) * std::max(0.0f, n.dot(l.light_direction));
    } else {
      face.shade = 1.0f;
    }
    const Eigen::Vector2f lo = face.xy[0].cwiseMin(face.xy[1]).cwiseMin(face.xy[2]);
    const Eigen::Vector2f hi = face.xy[0].cwiseMax(face.xy[1]).cwiseMax(face.xy[2]);
    soft_boxes_[size_t(f)] = pixel_box(lo.x() - grow, hi.x() + grow, lo.y() - grow, hi.y() + grow,
                                       settings_.width, settings_.height);
  }
}

const RenderResult& Renderer::render(const MatrixX3fR& ndc, const MeshArrays& mesh,
                                     const PlanarMap& texture) {
  if (texture.channels <= 0 || texture.width <= 0 || texture.height <= 0) {
    throw Error("renderer: empty texture");
  }
  const int w = settings_.width, h = settings_.height;
  prepare_faces(ndc, mesh);
  texture_ = &texture;
  mesh_ = &mesh;
  vertex_count_ = int(ndc.rows());
  bins_.build(soft_boxes_, w, h, settings_.tile_size);

  if (result_.image.width != w || result_.image.height != h ||
      result_.image.channels != texture.channels) {
    result_.image = Image(w, h, texture.channels);
  }
  if (result_.hard_mask.width != w || result_.hard_mask.height != h) {
    result_.hard_mask = Image(w, h, 1);
    result_.face.assign(size_t(w) * size_t(h), -1);
    result_.barycentrics.assign(size_t(w) * size_t(h) * 3, 0.0f);
  }
  if (settings_.soft_silhouette &&
      (result_.soft_mask.width != w || result_.soft_mask.height != h)) {
    result_.soft_mask = Image(w, h, 1);
  }

  const int threads = thread_count();
  depth_tiles_.resize(size_t(threads));
#pragma omp parallel num_threads(threads)
  {
    std::vector<float>& depth = depth_tiles_[size_t(omp_get_thread_num())];
    depth.resize(size_t(settings_.tile_size) * size_t(settings_.tile_size));
#pragma omp for schedule(static)
    for (int tile = 0; tile < bins_.tile_count(); ++tile) {
      hard_pass_tile(tile, depth);
      if (settings_.soft_silhouette) soft_pass_tile(tile);
    }
  }
  return result_;
}

void Renderer::hard_pass_tile(int tile, std::vector<float>& depth) {
  const int w = settings_.width, h = settings_.height, size = settings_.tile_size;
  const TileRect r = tile_rect(bins_, tile, w, h);
  std::fill(depth.begin(), depth.end(), kInitialDepth);
  for (int row = r.row0; row < r.row1; ++row) {
    for (int col = r.col0; col < r.col1; ++col)
      result_.face[size_t(row) * size_t(w) + size_t(col)] = -1;
  }
  for (int i = bins_.begin(tile); i < bins_.end(tile); ++i) {
    const int f = bins_.faces()[size_t(i)];
    const Face& face = faces_[size_t(f)];
    if (!face.front) continue;
    const Eigen::Vector2f lo = face.xy[0].cwiseMin(face.xy[1]).cwiseMin(face.xy[2]);
    const Eigen::Vector2f hi = face.xy[0].cwiseMax(face.xy[1]).cwiseMax(face.xy[2]);
    const PixelBox box = pixel_box(lo.x(), hi.x(), lo.y(), hi.y(), w, h);
    const int c0 = std::max(box.col_min, r.col0), c1 = std::min(box.col_max, r.col1 - 1);
    const int r0 = std::max(box.row_min, r.row0), r1 = std::min(box.row_max, r.row1 - 1);
    for (int row = r0; row <= r1; ++row) {
      for (int col = c0; col <= c1; ++col) {
        const Eigen::Vector3f b =
            barycentrics(pixel_center_ndc(col, row, w, h), face.xy, face.area2);
        if (b.minCoeff() < 0) continue;
        const float z = b.dot(face.z);
        float& d = depth[size_t(row - r.row0) * size_t(size) + size_t(col - r.col0)];
        if (z <= d) continue;
        d = z;
        const size_t pixel = size_t(row) * size_t(w) + size_t(col);
        result_.face[pixel] = f;
        for (int k = 0; k < 3; ++k) result_.barycentrics[pixel * 3 + size_t(k)] = b[k];
      }
    }
  }
  const int channels = result_.image.channels;
  for (int row = r.row0; row < r.row1; ++row) {
    for (int col = r.col0; col < r.col1; ++col) {
      const size_t pixel = size_t(row) * size_t(w) + size_t(col);
      float* colour = &result_.image.pixels[pixel * size_t(channels)];
      const int f = result_.face[pixel];
      result_.hard_mask.pixels[pixel] = f >= 0 ? 1.0f : 0.0f;
      if (f < 0) {
        std::fill(colour, colour + channels, 0.0f);
        result_.barycentrics[pixel * 3] = result_.barycentrics[pixel * 3 + 1] =
            result_.barycentrics[pixel * 3 + 2] = 0.0f;
        continue;
      }
      const Face& face = faces_[size_t(f)];
      const float* b = &result_.barycentrics[pixel * 3];
      const Eigen::Vector2f uv = b[0] * face.uv[0] + b[1] * face.uv[1] + b[2] * face.uv[2];
      sample_bilinear(*texture_, bilinear_tap(uv.x(), uv.y(), texture_->width, texture_->height),
                      colour);
      if (face.shade != 1.0f) {
        for (int c = 0; c < channels; ++c) colour[c] *= face.shade;
      }
    }
  }
}

void Renderer::soft_pass_tile(int tile) {
  const int w = settings_.width, h = settings_.height;
  const TileRect r = tile_rect(bins_, tile, w, h);
  for (int row = r.row0; row < r.row1; ++row) {
    for (int col = r.col0; col < r.col1; ++col) {
      const size_t pixel = size_t(row) * size_t(w) + size_t(col);
      if (result_.face[pixel] >= 0) {
        result_.soft_mask.pixels[pixel] = 1.0f;
        continue;
      }
      const Eigen::Vector2f p = pixel_center_ndc(col, row, w, h);
      double outside = 1.0;  // Π (1 − exp(−σ d²))
      int count = 0;
      for (int i = bins_.begin(tile); i < bins_.end(tile) && count < settings_.soft_max_faces;
           ++i) {
        const int f = bins_.faces()[size_t(i)];
        if (!contains(soft_boxes_[size_t(f)], col, row)) continue;
        const Face& face = faces_[size_t(f)];
        ++count;
        if (barycentrics(p, face.xy, face.area2).minCoeff() >= 0) {
          outside = 0.0;  // inside a (back) face
          break;
        }
        int feature;
        float t;
        const float d2 = boundary_distance2(p, face.xy, feature, t);
        outside *= -std::expm1(-double(settings_.soft_sharpness) * d2);
      }
      result_.soft_mask.pixels[pixel] = float(1.0 - outside);
    }
  }
}

const RenderGradient& Renderer::backward(const Image& image_gradient,
                                         const Image* soft_mask_gradient) {
  const int w = settings_.width, h = settings_.height;
  if (!texture_) throw Error("renderer: backward() before render()");
  if (settings_.shading)
    throw Error("renderer: shading is for dataset rendering; it has no backward");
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
  const int threads = thread_count();
  thread_xy_gradients_.resize(size_t(threads));
  thread_texture_gradients_.resize(size_t(threads));
#pragma omp parallel num_threads(threads)
  {
    const size_t t = size_t(omp_get_thread_num());
    std::vector<Eigen::Vector2f>& xy = thread_xy_gradients_[t];
    xy.assign(size_t(vertex_count_), Eigen::Vector2f::Zero());
    PlanarMap& texture_gradient = thread_texture_gradients_[t];
    if (!texture_gradient.same_shape(*texture_)) {
      texture_gradient = PlanarMap(texture_->channels, texture_->height, texture_->width);
    } else {
      texture_gradient.values.setZero();
    }
#pragma omp for schedule(static)
    for (int tile = 0; tile < bins_.tile_count(); ++tile) {
      hard_backward_tile(tile, image_gradient, xy, texture_gradient);
      if (soft_mask_gradient) soft_backward_tile(tile, *soft_mask_gradient, xy);
    }
  }
  gradient_.ndc = MatrixX3fR::Zero(vertex_count_, 3);
  gradient_.texture = thread_texture_gradients_[0];
  for (size_t t = 0; t < size_t(threads); ++t) {
    for (int v = 0; v < vertex_count_; ++v) {
      gradient_.ndc(v, 0) += thread_xy_gradients_[t][size_t(v)].x();
      gradient_.ndc(v, 1) += thread_xy_gradients_[t][size_t(v)].y();
    }
    if (t > 0) gradient_.texture.values += thread_texture_gradients_[t].values;
  }
  return gradient_;
}

void Renderer::hard_backward_tile(int tile, const Image& image_gradient,
                                  std::vector<Eigen::Vector2f>& xy,
                                  PlanarMap& texture_gradient) const {
  const int w = settings_.width, h = settings_.height, channels = result_.image.channels;
  const TileRect r = tile_rect(bins_, tile, w, h);
  std::vector<float> du(static_cast<size_t>(channels)), dv(static_cast<size_t>(channels));
  for (int row = r.row0; row < r.row1; ++row) {
    for (int col = r.col0; col < r.col1; ++col) {
      const size_t pixel = size_t(row) * size_t(w) + size_t(col);
      const int f = result_.face[pixel];
      if (f < 0) continue;
      const float* g = &image_gradient.pixels[pixel * size_t(channels)];
      const Face& face = faces_[size_t(f)];
      const float* b = &result_.barycentrics[pixel * 3];
      const Eigen::Vector2f uv = b[0] * face.uv[0] + b[1] * face.uv[1] + b[2] * face.uv[2];
      const BilinearTap tap = bilinear_tap(uv.x(), uv.y(), texture_->width, texture_->height);
      sample_bilinear_adjoint(texture_gradient, tap, g);
      sample_bilinear_uv_derivative(*texture_, tap, du.data(), dv.data());
      float g_u = 0, g_v = 0;
      for (int c = 0; c < channels; ++c) g_u += g[c] * du[size_t(c)], g_v += g[c] * dv[size_t(c)];
      if (g_u == 0 && g_v == 0) continue;
      Eigen::Vector3f g_w;
      for (int k = 0; k < 3; ++k)
        g_w[k] = g_u * face.uv[size_t(k)].x() + g_v * face.uv[size_t(k)].y();
      std::array<Eigen::Vector2f, 3> grad{Eigen::Vector2f::Zero(), Eigen::Vector2f::Zero(),
                                          Eigen::Vector2f::Zero()};
      barycentrics_backward(pixel_center_ndc(col, row, w, h), face.xy, face.area2, g_w, grad);
      for (int k = 0; k < 3; ++k) xy[size_t(mesh_->faces(f, k))] += grad[size_t(k)];
    }
  }
}

void Renderer::soft_backward_tile(int tile, const Image& soft_gradient,
                                  std::vector<Eigen::Vector2f>& xy) const {
  const int w = settings_.width, h = settings_.height;
  const TileRect r = tile_rect(bins_, tile, w, h);
  const double sigma = settings_.soft_sharpness;
  struct Term {
    int face, feature;
    float t;
    double q;  // 1 − exp(−σ d²)
  };
  std::vector<Term> terms(size_t(settings_.soft_max_faces));
  std::vector<double> suffix(size_t(settings_.soft_max_faces) + 1);
  for (int row = r.row0; row < r.row1; ++row) {
    for (int col = r.col0; col < r.col1; ++col) {
      const size_t pixel = size_t(row) * size_t(w) + size_t(col);
      const float g = soft_gradient.pixels[pixel];
      if (g == 0 || result_.face[pixel] >= 0) continue;
      const Eigen::Vector2f p = pixel_center_ndc(col, row, w, h);
      size_t n = 0;
      bool inside = false;
      for (int i = bins_.begin(tile); i < bins_.end(tile) && int(n) < settings_.soft_max_faces;
           ++i) {
        const int f = bins_.faces()[size_t(i)];
        if (!contains(soft_boxes_[size_t(f)], col, row)) continue;
        const Face& face = faces_[size_t(f)];
        if (barycentrics(p, face.xy, face.area2).minCoeff() >= 0) {
          inside = true;  // the mask is 1 there, with zero gradient
          break;
        }
        Term& term = terms[n++];
        term.face = f;
        const float d2 = boundary_distance2(p, face.xy, term.feature, term.t);
        term.q = -std::expm1(-sigma * d2);
      }
      if (inside || n == 0) continue;
      // d soft / d d²_k = −σ·exp(−σ d²_k)·Π_{j≠k} q_j, with the product from prefix and suffix.
      suffix[n] = 1.0;
      for (size_t k = n; k-- > 0;) suffix[k] = suffix[k + 1] * terms[k].q;
      double prefix = 1.0;
      for (size_t k = 0; k < n; ++k) {
        const Term& term = terms[k];
        const double others = prefix * suffix[k + 1];
        prefix *= term.q;
        const float g_d2 = float(-double(g) * sigma * (1.0 - term.q) * others);
        if (g_d2 == 0) continue;
        const Face& face = faces_[size_t(term.face)];
        std::array<Eigen::Vector2f, 3> grad{Eigen::Vector2f::Zero(), Eigen::Vector2f::Zero(),
                                            Eigen::Vector2f::Zero()};
        boundary_distance2_backward(p, face.xy, term.feature, term.t, g_d2, grad);
        for (int v = 0; v < 3; ++v) xy[size_t(mesh_->faces(term.face, v))] += grad[size_t(v)];
      }
    }
  }
}

}  // namespace meshinv::render
