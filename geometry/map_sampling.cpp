#include "geometry/map_sampling.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "geometry/error.h"

namespace meshinv {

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
