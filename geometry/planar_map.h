#pragma once
// A C×H×W float32 map in PyTorch's layout (channel planes, row-major): textures, mesh
// (displacement) maps and their gradients. Row 0 is the north pole (v = 1).
#include <Eigen/Core>

namespace meshinv {

struct PlanarMap {
  int channels = 0, height = 0, width = 0;
  Eigen::VectorXf values;  // channels·height·width

  PlanarMap() = default;
  PlanarMap(int c, int h, int w)
      : channels(c), height(h), width(w), values(Eigen::VectorXf::Zero(Eigen::Index(c) * h * w)) {}

  float& at(int c, int y, int x) { return values[(Eigen::Index(c) * height + y) * width + x]; }
  float at(int c, int y, int x) const { return values[(Eigen::Index(c) * height + y) * width + x]; }
  Eigen::Index plane_size() const { return Eigen::Index(height) * width; }
  bool same_shape(const PlanarMap& other) const {
    return channels == other.channels && height == other.height && width == other.width;
  }
};

}  // namespace meshinv
