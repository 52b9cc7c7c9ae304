#include "core/nn/conv2d.h"

#include <omp.h>

#include <algorithm>
#include <cstring>

#include "geometry/error.h"

namespace meshinv::nn {
namespace {

// A band's column matrix holds about this many floats (1 MiB): big enough for an efficient
// GEMM, small enough to stay in the core's L2 between im2col and the product (bench:
// generator_bench, docs/performance.md).
constexpr Eigen::Index kBandColumnFloats = Eigen::Index(1) << 18;

using StridedMap = Eigen::Map<MatrixXfR, 0, Eigen::OuterStride<>>;
using ConstStridedMap = Eigen::Map<const MatrixXfR, 0, Eigen::OuterStride<>>;

void grow(Eigen::VectorXf& buffer, Eigen::Index size) {
  if (buffer.size() < size) buffer.resize(size);
}

}  // namespace

Conv2d::Conv2d(const std::string& name, int in_channels, int out_channels,
               const Conv2dOptions& options)
    : in_(in_channels), out_(out_channels), options_(options) {
  if (in_ < 1 || out_ < 1 || options.kernel_h < 1 || options.kernel_w < 1 || options.stride_h < 1 ||
      options.stride_w < 1 || options.pad_h < 0 || options.pad_w < 0) {
    throw Error(name + ": invalid convolution (channels, kernel and stride must be positive)");
  }
  weight.name = name + ".weight";
  weight.resize({out_, in_, options.kernel_h, options.kernel_w});
  weight.value.set_zero();
  if (options.bias) {
    bias.name = name + ".bias";
    bias.resize({out_, 1, 1, 1});
    bias.value.set_zero();
  }
}

Shape Conv2d::output_shape(const Shape& input) const {
  const Conv2dOptions& o = options_;
  return {input.n, out_, (input.h + 2 * o.pad_h - o.kernel_h) / o.stride_h + 1,
          (input.w + 2 * o.pad_w - o.kernel_w) / o.stride_w + 1};
}

double Conv2d::forward_flops(const Shape& input) const {
  const Shape output = output_shape(input);
  return 2.0 * double(output.count()) * in_ * options_.kernel_h * options_.kernel_w;
}

std::vector<Parameter*> Conv2d::parameters() {
  if (options_.bias) return {&weight, &bias};
  return {&weight};
}

bool Conv2d::is_pointwise() const {
  const Conv2dOptions& o = options_;
  return o.kernel_h == 1 && o.kernel_w == 1 && o.stride_h == 1 && o.stride_w == 1 && o.pad_h == 0 &&
         o.pad_w == 0;
}

void Conv2d::check_input(const Shape& input) const {
  const Conv2dOptions& o = options_;
  if (input.c != in_) {
    throw Error(weight.name + ": input has " + std::to_string(input.c) +
                " channels, the layer takes " + std::to_string(in_));
  }
  if (input.h + 2 * o.pad_h < o.kernel_h || input.w + 2 * o.pad_w < o.kernel_w || input.n < 1) {
    throw Error(weight.name + ": input " + input.to_string() + " is smaller than the kernel");
  }
  // Replicate and circular padding read real rows/columns: PyTorch requires pad < size for
  // circular; replicate of an empty axis is meaningless.
  if ((o.mode_h == PaddingMode::circular && o.pad_h > input.h) ||
      (o.mode_w == PaddingMode::circular && o.pad_w > input.w)) {
    throw Error(weight.name + ": circular padding larger than the input " + input.to_string());
  }
}

void Conv2d::plan_bands(const Shape& input) {
  output_ = output_shape(input);
  const Conv2dOptions& o = options_;
  const Eigen::Index k = Eigen::Index(in_) * o.kernel_h * o.kernel_w;
  const int rows = int(std::clamp<Eigen::Index>(kBandColumnFloats / (k * output_.w), 1, output_.h));
  bands_.clear();
  for (int b = 0; b < input.n; ++b) {
    for (int y = 0; y < output_.h; y += rows)
      bands_.push_back({b, y, std::min(rows, output_.h - y)});
  }
  bands_per_sample_ = int(bands_.size()) / input.n;

  column_source_.resize(size_t(o.kernel_w) * output_.w);
  for (int kx = 0; kx < o.kernel_w; ++kx) {
    for (int x = 0; x < output_.w; ++x) {
      column_source_[size_t(kx) * output_.w + x] =
          padded_source(x * o.stride_w - o.pad_w + kx, input.w, o.mode_w);
    }
  }
  // Per kernel column, the output columns whose input column is c·stride − pad + kx, inside the
  // input (stride 1 only): those copy/add as one contiguous run.
  interior_.assign(size_t(o.kernel_w), {0, 0});
  if (o.stride_w == 1) {
    for (int kx = 0; kx < o.kernel_w; ++kx) {
      const int begin = std::clamp(o.pad_w - kx, 0, output_.w);
      const int end = std::clamp(input.w + o.pad_w - kx, begin, output_.w);
      interior_[size_t(kx)] = {begin, end};
    }
  }
  workspaces_.resize(size_t(omp_get_max_threads()));
  const Eigen::Index band_columns = k * rows * output_.w;
  for (Workspace& work : workspaces_) {
    if (!is_pointwise()) grow(work.columns, band_columns);
  }
}

void Conv2d::gather_columns(const Tensor& x, const Band& band, float* columns) const {
  const Conv2dOptions& o = options_;
  const int wo = output_.w;
  const Eigen::Index band_size = Eigen::Index(band.rows) * wo;
  for (int ci = 0; ci < in_; ++ci) {
    const float* plane = x.plane(band.sample, ci);
    for (int ky = 0; ky < o.kernel_h; ++ky) {
      for (int kx = 0; kx < o.kernel_w; ++kx) {
        float* row = columns + (Eigen::Index(ci * o.kernel_h + ky) * o.kernel_w + kx) * band_size;
        const int* source = column_source_.data() + size_t(kx) * wo;
        for (int r = 0; r < band.rows; ++r, row += wo) {
          const int sy =
              padded_source((band.first_row + r) * o.stride_h - o.pad_h + ky, x.h(), o.mode_h);
          if (sy < 0) {
            std::fill(row, row + wo, 0.0f);
            continue;
          }
          const float* in = plane + Eigen::Index(sy) * x.w();
          const auto [begin, end] = interior_[size_t(kx)];
          for (int c = 0; c < begin; ++c) row[c] = source[c] >= 0 ? in[source[c]] : 0.0f;
          if (end > begin)
            std::memcpy(row + begin, in + source[begin], sizeof(float) * size_t(end - begin));
          for (int c = std::max(begin, end); c < wo; ++c)
            row[c] = source[c] >= 0 ? in[source[c]] : 0.0f;
        }
      }
    }
  }
}

void Conv2d::scatter_columns(const float* column_gradient, const Band& band,
                             float* sample_gradient) const {
  const Conv2dOptions& o = options_;
  const Shape& input = input_->shape();
  const int wo = output_.w;
  const Eigen::Index band_size = Eigen::Index(band.rows) * wo;
  for (int ci = 0; ci < in_; ++ci) {
    float* plane = sample_gradient + Eigen::Index(ci) * input.h * input.w;
    for (int ky = 0; ky < o.kernel_h; ++ky) {
      for (int kx = 0; kx < o.kernel_w; ++kx) {
        const float* row =
            column_gradient + (Eigen::Index(ci * o.kernel_h + ky) * o.kernel_w + kx) * band_size;
        const int* source = column_source_.data() + size_t(kx) * wo;
        for (int r = 0; r < band.rows; ++r, row += wo) {
          const int sy =
              padded_source((band.first_row + r) * o.stride_h - o.pad_h + ky, input.h, o.mode_h);
          if (sy < 0) continue;
          float* in = plane + Eigen::Index(sy) * input.w;
          const auto [begin, end] = interior_[size_t(kx)];
          for (int c = 0; c < begin; ++c) {
            if (source[c] >= 0) in[source[c]] += row[c];
          }
          if (end > begin) {
            Eigen::Map<Eigen::ArrayXf>(in + source[begin], end - begin) +=
                Eigen::Map<const Eigen::ArrayXf>(row + begin, end - begin);
          }
          for (int c = std::max(begin, end); c < wo; ++c) {
            if (source[c] >= 0) in[source[c]] += row[c];
          }
        }
      }
    }
  }
}

void Conv2d::forward(const Tensor& x, Tensor& y) {
  check_input(x.shape());
  input_ = &x;
  plan_bands(x.shape());
  y.resize(output_);
  const Eigen::Index k = weight.value.sample_size();
  const Eigen::Index plane = Eigen::Index(output_.h) * output_.w;
  const Eigen::Index input_plane = x.plane_size();
  const Eigen::Map<const MatrixXfR> w(weight.value.data(), out_, k);
  const bool pointwise = is_pointwise();
#pragma omp parallel for schedule(dynamic)
  for (size_t j = 0; j < bands_.size(); ++j) {
    const Band& band = bands_[j];
    const Eigen::Index size = Eigen::Index(band.rows) * output_.w;
    Workspace& work = workspaces_[size_t(omp_get_thread_num())];
    const float* columns = x.plane(band.sample, 0) + Eigen::Index(band.first_row) * x.w();
    Eigen::Index stride = input_plane;
    if (!pointwise) {
      gather_columns(x, band, work.columns.data());
      columns = work.columns.data();
      stride = size;
    }
    StridedMap out(y.plane(band.sample, 0) + Eigen::Index(band.first_row) * output_.w, out_, size,
                   Eigen::OuterStride<>(plane));
    out.noalias() = w * ConstStridedMap(columns, k, size, Eigen::OuterStride<>(stride));
    if (options_.bias) out.colwise() += bias.value.flat();
  }
}

void Conv2d::backward_band(const Tensor& dy, const Band& band, Workspace& work,
                           float* sample_gradient, bool input_gradient, bool weight_gradients) {
  const Eigen::Index k = weight.value.sample_size();
  const Eigen::Index size = Eigen::Index(band.rows) * output_.w;
  const Eigen::Index plane = Eigen::Index(output_.h) * output_.w;
  const Eigen::Index input_plane = input_->plane_size();
  const ConstStridedMap upstream(
      dy.plane(band.sample, 0) + Eigen::Index(band.first_row) * output_.w, out_, size,
      Eigen::OuterStride<>(plane));
  const Eigen::Map<const MatrixXfR> w(weight.value.data(), out_, k);
  const Eigen::Index band_offset = Eigen::Index(band.first_row) * input_->w();
  if (weight_gradients) {
    if (is_pointwise()) {
      work.weight_gradient.noalias() +=
          upstream * ConstStridedMap(input_->plane(band.sample, 0) + band_offset, k, size,
                                     Eigen::OuterStride<>(input_plane))
                         .transpose();
    } else {
      gather_columns(*input_, band, work.columns.data());
      work.weight_gradient.noalias() +=
          upstream * Eigen::Map<const MatrixXfR>(work.columns.data(), k, size).transpose();
    }
  }
  if (!input_gradient) return;
  if (is_pointwise()) {
    StridedMap(sample_gradient + band_offset, k, size, Eigen::OuterStride<>(input_plane))
        .noalias() += w.transpose() * upstream;
  } else {
    grow(work.column_gradient, k * size);
    Eigen::Map<MatrixXfR>(work.column_gradient.data(), k, size).noalias() =
        w.transpose() * upstream;
    scatter_columns(work.column_gradient.data(), band, sample_gradient);
  }
}

void Conv2d::backward(const Tensor& dy, Tensor* dx, bool weight_gradients) {
  check_shape(dy, output_, weight.name + " output gradient");
  const Eigen::Index k = weight.value.sample_size();
  const int samples = input_->n();
  if (weight_gradients) {
    for (Workspace& work : workspaces_) work.weight_gradient.setZero(out_, k);
  }
  if (dx) dx->resize(input_->shape());
  const int threads = int(workspaces_.size());
  if (samples >= threads || !dx) {
    // Whole samples per thread: each writes only its own sample's input gradient. A static
    // schedule fixes which samples each thread's weight-gradient copy sums, so that training is
    // bit-identical from run to run (exact resume, core/train/gan_trainer.h).
#pragma omp parallel for schedule(static)
    for (int b = 0; b < samples; ++b) {
      Workspace& work = workspaces_[size_t(omp_get_thread_num())];
      float* gradient = dx ? dx->sample(b) : nullptr;
      if (dx) std::fill(gradient, gradient + input_->sample_size(), 0.0f);
      for (int j = 0; j < bands_per_sample_; ++j) {
        backward_band(dy, bands_[size_t(b * bands_per_sample_ + j)], work, gradient, dx,
                      weight_gradients);
      }
    }
  } else {
    // Fewer samples than threads: the bands of a sample overlap in the input, so each thread
    // accumulates into its own copy and the copies are summed. A static schedule fixes which
    // bands each copy sums, so the result is bit-identical from run to run (the inversion's
    // reproducibility depends on it).
    for (int b = 0; b < samples; ++b) {
#pragma omp parallel
      {
        Workspace& work = workspaces_[size_t(omp_get_thread_num())];
        work.input_gradient.setZero(input_->sample_size());
#pragma omp for schedule(static)
        for (int j = 0; j < bands_per_sample_; ++j) {
          backward_band(dy, bands_[size_t(b * bands_per_sample_ + j)], work,
                        work.input_gradient.data(), true, weight_gradients);
        }
      }
      Eigen::Map<Eigen::VectorXf> gradient(dx->sample(b), input_->sample_size());
      gradient = workspaces_[0].input_gradient;
      for (size_t t = 1; t < workspaces_.size(); ++t) gradient += workspaces_[t].input_gradient;
    }
  }
  if (!weight_gradients) return;
  Eigen::Map<MatrixXfR> dw(weight.gradient.data(), out_, k);
  for (const Workspace& work : workspaces_) dw += work.weight_gradient;
  if (options_.bias) {
    for (int b = 0; b < samples; ++b) {
      bias.gradient.flat() +=
          Eigen::Map<const MatrixXfR>(dy.sample(b), out_, output_.h * output_.w).rowwise().sum();
    }
  }
}

}  // namespace meshinv::nn
