#include "core/loss/point_sampling.h"

#include <cmath>

#include "geometry/error.h"

namespace meshinv::loss {

namespace {

// Where channel c of pixel (x, y) lives: data[c·channel_stride + (y·W + x)·pixel_stride].
template <class T>
struct Strided {
  T* data;
  int width, height, channels;
  Eigen::Index channel_stride, pixel_stride;
};

Strided<const float> strided(const Image& image) {
  return {image.pixels.data(), image.width, image.height, image.channels, 1, image.channels};
}
Strided<float> strided(Image& image) {
  return {image.pixels.data(), image.width, image.height, image.channels, 1, image.channels};
}
Strided<const float> strided(const PlanarMap& map) {
  return {map.values.data(), map.width, map.height, map.channels, map.plane_size(), 1};
}
Strided<float> strided(PlanarMap& map) {
  return {map.values.data(), map.width, map.height, map.channels, map.plane_size(), 1};
}

// The four taps of one lookup; a tap outside the map has weight 0 (zero padding).
struct Taps {
  Eigen::Index offset[4];
  double weight[4];
};

template <class T>
Taps taps_at(const Strided<T>& m, double x, double y) {
  const double px = (x + 1) / 2 * (m.width - 1), py = (1 - y) / 2 * (m.height - 1);
  const double fx = std::floor(px), fy = std::floor(py);
  const double wx = px - fx, wy = py - fy;
  const int x0 = int(fx), y0 = int(fy);
  Taps t;
  for (int k = 0; k < 4; ++k) {
    const int tx = x0 + (k & 1), ty = y0 + (k >> 1);
    const bool inside = tx >= 0 && tx < m.width && ty >= 0 && ty < m.height;
    t.weight[k] = inside ? ((k & 1) ? wx : 1 - wx) * ((k >> 1) ? wy : 1 - wy) : 0.0;
    t.offset[k] = inside ? (Eigen::Index(ty) * m.width + tx) * m.pixel_stride : 0;
  }
  return t;
}

void check_positions(const Eigen::MatrixX2d& positions) {
  if (!positions.allFinite()) throw Error("point sampling: a point position is not finite");
}

template <class T>
Eigen::MatrixXd sample(const Strided<T>& m, const Eigen::MatrixX2d& positions) {
  check_positions(positions);
  Eigen::MatrixXd samples(positions.rows(), m.channels);
  for (Eigen::Index i = 0; i < positions.rows(); ++i) {
    const Taps t = taps_at(m, positions(i, 0), positions(i, 1));
    for (int c = 0; c < m.channels; ++c) {
      const T* channel = m.data + c * m.channel_stride;
      double v = 0;
      for (int k = 0; k < 4; ++k) v += t.weight[k] * double(channel[t.offset[k]]);
      samples(i, c) = v;
    }
  }
  return samples;
}

void adjoint(const Eigen::MatrixXd& g, const Eigen::MatrixX2d& positions, Strided<float> m) {
  check_positions(positions);
  if (g.rows() != positions.rows() || g.cols() != m.channels) {
    throw Error("point sampling adjoint: the sample gradient is " + std::to_string(g.rows()) +
                " by " + std::to_string(g.cols()) + ", expected " +
                std::to_string(positions.rows()) + " by " + std::to_string(m.channels));
  }
  for (Eigen::Index i = 0; i < positions.rows(); ++i) {
    const Taps t = taps_at(m, positions(i, 0), positions(i, 1));
    for (int c = 0; c < m.channels; ++c) {
      float* channel = m.data + c * m.channel_stride;
      for (int k = 0; k < 4; ++k) channel[t.offset[k]] += float(t.weight[k] * g(i, c));
    }
  }
}

}  // namespace

Eigen::MatrixXd sample_at_points(const Image& image, const Eigen::MatrixX2d& positions) {
  return sample(strided(image), positions);
}

Eigen::MatrixXd sample_at_points(const PlanarMap& map, const Eigen::MatrixX2d& positions) {
  return sample(strided(map), positions);
}

void sample_at_points_adjoint(const Eigen::MatrixXd& sample_gradient,
                              const Eigen::MatrixX2d& positions, Image& gradient) {
  adjoint(sample_gradient, positions, strided(gradient));
}

void sample_at_points_adjoint(const Eigen::MatrixXd& sample_gradient,
                              const Eigen::MatrixX2d& positions, PlanarMap& gradient) {
  adjoint(sample_gradient, positions, strided(gradient));
}

}  // namespace meshinv::loss
