#include "geometry/map_sampling.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "geometry/error.h"

namespace meshinv {

BilinearTap bilinear_tap(float u, float v, int width, int height) {
  BilinearTap tap;
  // In double: at 512 texels a float u·W loses ~3e-5 texel, visible against the reference.
  const double px = double(u) * width - 0.5;
  const double fx = std::floor(px);
  tap.wx = float(px - fx);
  const int x = int(fx) % width;
  tap.x0 = x < 0 ? x + width : x;
  tap.x1 = tap.x0 + 1 == width ? 0 : tap.x0 + 1;

  if (height == 1) return tap;
  double py = (1.0 - double(v)) * (height - 1);
  py = std::fmin(std::fmax(py, 0.0), double(height - 1));
  const int y0 = std::min(int(py), height - 2);
  tap.y0 = y0;
  tap.y1 = y0 + 1;
  tap.wy = float(py - y0);
  return tap;
}

void sample_bilinear(const PlanarMap& map, const BilinearTap& t, float* out) {
  const float w00 = (1 - t.wx) * (1 - t.wy), w10 = t.wx * (1 - t.wy);
  const float w01 = (1 - t.wx) * t.wy, w11 = t.wx * t.wy;
  const Eigen::Index plane = map.plane_size();
  const float* row0 = map.values.data() + Eigen::Index(t.y0) * map.width;
  const float* row1 = map.values.data() + Eigen::Index(t.y1) * map.width;
  for (int c = 0; c < map.channels; ++c) {
    const Eigen::Index o = c * plane;
    out[c] =
        w00 * row0[o + t.x0] + w10 * row0[o + t.x1] + w01 * row1[o + t.x0] + w11 * row1[o + t.x1];
  }
}

void sample_bilinear_adjoint(PlanarMap& gradient, const BilinearTap& t, const float* g) {
  const float w00 = (1 - t.wx) * (1 - t.wy), w10 = t.wx * (1 - t.wy);
  const float w01 = (1 - t.wx) * t.wy, w11 = t.wx * t.wy;
  const Eigen::Index plane = gradient.plane_size();
  float* row0 = gradient.values.data() + Eigen::Index(t.y0) * gradient.width;
  float* row1 = gradient.values.data() + Eigen::Index(t.y1) * gradient.width;
  for (int c = 0; c < gradient.channels; ++c) {
    const Eigen::Index o = c * plane;
    row0[o + t.x0] += w00 * g[c];
    row0[o + t.x1] += w10 * g[c];
    row1[o + t.x0] += w01 * g[c];
    row1[o + t.x1] += w11 * g[c];
  }
}

void sample_bilinear_uv_derivative(const PlanarMap& map, const BilinearTap& t, float* du,
                                   float* dv) {
  const Eigen::Index plane = map.plane_size();
  const float* row0 = map.values.data() + Eigen::Index(t.y0) * map.width;
  const float* row1 = map.values.data() + Eigen::Index(t.y1) * map.width;
  // px = u·W − 0.5 and py = (1 − v)(H − 1): chain d/dpx by W and d/dpy by −(H − 1).
  const float dpx_du = float(map.width), dpy_dv = -float(map.height - 1);
  for (int c = 0; c < map.channels; ++c) {
    const Eigen::Index o = c * plane;
    const float a = row0[o + t.x0], b = row0[o + t.x1], d = row1[o + t.x0], e = row1[o + t.x1];
    du[c] = ((1 - t.wy) * (b - a) + t.wy * (e - d)) * dpx_du;
    dv[c] = ((1 - t.wx) * (d - a) + t.wx * (e - b)) * dpy_dv;
  }
}

MatrixX2fR topology_uvs(const Mesh& mesh) {
  if (!mesh.has_halfedge_texcoords2D()) throw Error("mesh has no per-corner UVs");
  MatrixX2fR uvs = MatrixX2fR::Zero(Eigen::Index(mesh.n_vertices()), 2);
  Eigen::VectorXi counts = Eigen::VectorXi::Zero(Eigen::Index(mesh.n_vertices()));
  for (const Mesh::FaceHandle f : mesh.faces()) {
    for (const Mesh::HalfedgeHandle h : mesh.fh_range(f)) {
      const int v = mesh.to_vertex_handle(h).idx();
      const Mesh::TexCoord2D& t = mesh.texcoord2D(h);
      uvs(v, 0) += t[0] >= 1.0f ? 0.0f : t[0];
      uvs(v, 1) += t[1];
      ++counts[v];
    }
  }
  for (Eigen::Index v = 0; v < uvs.rows(); ++v) {
    if (counts[v] > 0) uvs.row(v) /= float(counts[v]);
  }
  return uvs;
}

PointSampler::PointSampler(const MatrixX2fR& uvs, int width, int height)
    : width_(width), height_(height) {
  taps_.reserve(size_t(uvs.rows()));
  for (Eigen::Index i = 0; i < uvs.rows(); ++i) {
    taps_.push_back(bilinear_tap(uvs(i, 0), uvs(i, 1), width, height));
  }
}

void PointSampler::check_map(const PlanarMap& map) const {
  if (map.width != width_ || map.height != height_) {
    throw Error("map is " + std::to_string(map.height) + "x" + std::to_string(map.width) +
                ", the sampler was built for " + std::to_string(height_) + "x" +
                std::to_string(width_));
  }
}

Eigen::MatrixXf PointSampler::sample(const PlanarMap& map) const {
  check_map(map);
  Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> out(
      Eigen::Index(taps_.size()), map.channels);
  for (size_t i = 0; i < taps_.size(); ++i) {
    sample_bilinear(map, taps_[i], out.data() + Eigen::Index(i) * map.channels);
  }
  return out;
}

PlanarMap PointSampler::sample_adjoint(const Eigen::MatrixXf& samples_gradient) const {
  if (samples_gradient.rows() != Eigen::Index(taps_.size())) {
    throw Error("sample gradient has " + std::to_string(samples_gradient.rows()) + " rows for " +
                std::to_string(taps_.size()) + " points");
  }
  const int channels = int(samples_gradient.cols());
  PlanarMap gradient(channels, height_, width_);
  std::vector<float> g(static_cast<size_t>(channels));
  for (size_t i = 0; i < taps_.size(); ++i) {
    for (int c = 0; c < channels; ++c) g[size_t(c)] = samples_gradient(Eigen::Index(i), c);
    sample_bilinear_adjoint(gradient, taps_[i], g.data());
  }
  return gradient;
}

}  // namespace meshinv
