#pragma once
// The activations, weights and gradients of core/nn: a contiguous float32 array in PyTorch's NCHW
// layout (batch, channel, row, column). Vectors and matrices are tensors with h = w = 1 (Linear
// weights are out × in × 1 × 1, conv kernels Cout × Cin × kh × kw, as PyTorch stores them).
//
// Storage only grows: resizing to a smaller or equal element count keeps it (and, for an equal
// count, the values). Layers resize their outputs on every call and networks reuse gradient
// buffers across scales, and fresh pages are expensive here (build-notes: ~15 µs per 4 KiB page).
#include <Eigen/Core>
#include <Eigen/StdVector>
#include <string>
#include <vector>

namespace meshinv::nn {

using MatrixXfR = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct Shape {
  int n = 0, c = 0, h = 0, w = 0;
  Eigen::Index count() const { return Eigen::Index(n) * c * h * w; }
  bool operator==(const Shape& o) const { return n == o.n && c == o.c && h == o.h && w == o.w; }
  bool operator!=(const Shape& o) const { return !(*this == o); }
  std::string to_string() const;  // "(n, c, h, w)"
};

class Tensor {
 public:
  Tensor() = default;
  explicit Tensor(Shape shape) { resize(shape); }
  Tensor(int n, int c, int h = 1, int w = 1) { resize({n, c, h, w}); }

  // Changes the shape; the values are unspecified afterwards unless the element count is equal
  // (then they are kept, reinterpreted in the new shape).
  void resize(Shape shape) {
    shape_ = shape;
    size_ = shape.count();
    if (Eigen::Index(storage_.size()) < size_) storage_.resize(size_t(size_));
  }
  void resize(int n, int c, int h = 1, int w = 1) { resize({n, c, h, w}); }
  void set_zero() { flat().setZero(); }

  const Shape& shape() const { return shape_; }
  int n() const { return shape_.n; }
  int c() const { return shape_.c; }
  int h() const { return shape_.h; }
  int w() const { return shape_.w; }
  Eigen::Index size() const { return size_; }
  Eigen::Index plane_size() const { return Eigen::Index(shape_.h) * shape_.w; }
  Eigen::Index sample_size() const { return Eigen::Index(shape_.c) * plane_size(); }

  float* data() { return storage_.data(); }
  const float* data() const { return storage_.data(); }
  float* sample(int b) { return data() + b * sample_size(); }
  const float* sample(int b) const { return data() + b * sample_size(); }
  float* plane(int b, int c) { return sample(b) + c * plane_size(); }
  const float* plane(int b, int c) const { return sample(b) + c * plane_size(); }
  float& at(int b, int c, int y, int x) { return plane(b, c)[Eigen::Index(y) * shape_.w + x]; }
  float at(int b, int c, int y, int x) const { return plane(b, c)[Eigen::Index(y) * shape_.w + x]; }

  Eigen::Map<Eigen::VectorXf> flat() { return {data(), size_}; }
  Eigen::Map<const Eigen::VectorXf> flat() const { return {data(), size_}; }
  // n by c·h·w: one row per sample (for Linear layers, a batch of vectors).
  Eigen::Map<MatrixXfR> rows() { return {data(), shape_.n, sample_size()}; }
  Eigen::Map<const MatrixXfR> rows() const { return {data(), shape_.n, sample_size()}; }

 private:
  Shape shape_;
  Eigen::Index size_ = 0;
  // At least size_ floats, aligned for Eigen's widest packets: Eigen's vectorised reductions
  // start at an alignment boundary, so with unaligned storage their summation order, and the
  // rounding, would depend on where the allocator put the buffer (the inversion promises
  // bit-identical results for the same inputs).
  std::vector<float, Eigen::aligned_allocator<float>> storage_;
};

// A trainable tensor and the gradient accumulated for it (same shape); `name` is its key in model
// files (PyTorch's state-dict name).
struct Parameter {
  std::string name;
  Tensor value;
  Tensor gradient;

  void resize(Shape shape) {
    value.resize(shape);
    gradient.resize(shape);
    gradient.set_zero();
  }
};

// Throws meshinv::Error "`what`: expected shape A, got B" unless `tensor` has shape `expected`.
void check_shape(const Tensor& tensor, const Shape& expected, const std::string& what);

}  // namespace meshinv::nn
