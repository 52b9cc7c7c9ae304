#include "core/nn/conv2d.h"

#include <omp.h>

#include <algorithm>
#include <cstring>

#include "core/nn/bf16_products.h"
#include "core/nn/narrow_conv2d.h"
#include "core/nn/space_to_depth.h"
#include "geometry/error.h"

namespace meshinv::nn {
namespace {

// A band's column matrix holds about this many floats (1 MiB): big enough for an efficient
// GEMM, small enough to stay in the core's L2 between im2col and the product (bench:
// generator_bench, docs/performance.md).
constexpr Eigen::Index kBandColumnFloats = Eigen::Index(1) << 18;
// Below these the Winograd transforms cost more than the multiplies they save (the 32 × 16 maps
// of the trunk, the 3-channel heads; bench: generator_bench BM_Conv).
constexpr int kWinogradMinChannels = 16;
constexpr Eigen::Index kWinogradMinPlane = 64 * 32;

// Rows (or columns) a kernel of `size` taps spaced `dilation` apart spans.
int extent(int size, int dilation) { return dilation * (size - 1) + 1; }

using StridedMap = Eigen::Map<MatrixXfR, 0, Eigen::OuterStride<>>;
using ConstStridedMap = Eigen::Map<const MatrixXfR, 0, Eigen::OuterStride<>>;

void grow(Eigen::VectorXf& buffer, Eigen::Index size) {
  if (buffer.size() < size) buffer.resize(size);
}

// out = weight (rows × k) · columns (k × out.cols(), rows `stride` apart): Eigen's fp32 product,
// or with `packed` (the same weight as bf16::pack_left packed it) the bf16 one, through the
// thread's `packed_columns`.
void band_product(const Eigen::Ref<const MatrixXfR>& weight, const Bf16PackedMatrix* packed,
                  const float* columns, Eigen::Index stride, std::vector<uint32_t>& packed_columns,
                  StridedMap& out) {
  const int k = int(weight.cols()), size = int(out.cols());
  if (!packed) {
    out.noalias() = weight * ConstStridedMap(columns, k, size, Eigen::OuterStride<>(stride));
    return;
  }
  packed_columns.resize(bf16::packed_right_words(k, size));
  bf16::pack_right(columns, k, size, int(stride), packed_columns.data());
  bf16::multiply(packed->words(), int(weight.rows()), k, packed_columns.data(), size, out.data(),
                 int(out.outerStride()));
}

// Rows per band of a product with `k` × (rows · width) columns: about kBandColumnFloats, and at
// least one band per thread where the rows allow it. A single band would be left to Eigen's own
// threads, whose GEMM spin-waits between its blocks (6 % of an inversion's CPU on 2 threads,
// docs/performance.md).
int band_rows(Eigen::Index k, int width, int height, int samples) {
  const int rows = int(std::clamp<Eigen::Index>(kBandColumnFloats / (k * width), 1, height));
  const int bands_wanted = (omp_get_max_threads() + samples - 1) / samples;
  return std::min(rows, std::max(1, (height + bands_wanted - 1) / bands_wanted));
}

}  // namespace

Conv2d::Conv2d(const std::string& name, int in_channels, int out_channels,
               const Conv2dOptions& options)
    : in_(in_channels), out_(out_channels), options_(options) {
  if (in_ < 1 || out_ < 1 || options.kernel_h < 1 || options.kernel_w < 1 || options.stride_h < 1 ||
      options.stride_w < 1 || options.pad_h < 0 || options.pad_w < 0 || options.dilation_h < 1 ||
      options.dilation_w < 1) {
    throw Error(name +
                ": invalid convolution (channels, kernel, stride and dilation must be positive)");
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
  return {input.n, out_,
          (input.h + 2 * o.pad_h - extent(o.kernel_h, o.dilation_h)) / o.stride_h + 1,
          (input.w + 2 * o.pad_w - extent(o.kernel_w, o.dilation_w)) / o.stride_w + 1};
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

bool Conv2d::is_dilated() const { return options_.dilation_h != 1 || options_.dilation_w != 1; }

bool Conv2d::uses_winograd(const Shape& input) const {
  const Conv2dOptions& o = options_;
  return !is_dilated() && o.kernel_h == 3 && o.kernel_w == 3 && o.stride_h == 1 &&
         o.stride_w == 1 && o.pad_h == 1 && o.pad_w == 1 && o.mode_h == PaddingMode::zeros &&
         in_ >= kWinogradMinChannels && out_ >= kWinogradMinChannels &&
         Eigen::Index(input.h) * input.w >= kWinogradMinPlane;
}

bool Conv2d::fuses_epilogue(const Shape& input) const {
  return uses_winograd(input) && !options_.bias;
}

void Conv2d::plan_winograd(const Shape& input) {
  if (input.h == winograd_input_.h && input.w == winograd_input_.w) return;
  winograd_input_ = input;
  const int h = input.h, w = input.w;
  const auto inside = [](int i, int size) { return i >= 0 && i < size ? i : -1; };
  // Forward: result (i, j) reads padded (i + a, j + e), i.e. x row i + a − 1 (zero outside) and
  // column j + e − 1 through the x padding mode.
  forward_plan_.out_h = h;
  forward_plan_.out_w = w;
  forward_plan_.rows.resize(size_t(h) + 2);
  for (int t = 0; t < h + 2; ++t) forward_plan_.rows[size_t(t)] = inside(t - 1, h);
  forward_plan_.columns.resize(size_t(w) + 2);
  for (int t = 0; t < w + 2; ++t)
    forward_plan_.columns[size_t(t)] = padded_source(t - 1, w, options_.mode_w);
  forward_plan_.destination.resize(size_t(w));
  for (int j = 0; j < w; ++j) forward_plan_.destination[size_t(j)] = j;
  forward_plan_.accumulate.assign(size_t(w), 0);
  // Input gradient: the gradient of padded column c (c < w + 2) is the flipped kernel's
  // correlation of dy around it (dy rows t − 1, columns t − 2, zero outside), and goes to x
  // column padded_source(c − 1): the two border columns add into the ones they replicate.
  adjoint_plan_.out_h = h;
  adjoint_plan_.out_w = w + 2;
  adjoint_plan_.rows = forward_plan_.rows;
  adjoint_plan_.columns.resize(size_t(w) + 4);
  for (int t = 0; t < w + 4; ++t) adjoint_plan_.columns[size_t(t)] = inside(t - 2, w);
  adjoint_plan_.destination.resize(size_t(w) + 2);
  adjoint_plan_.accumulate.assign(size_t(w) + 2, 0);
  for (int c = 0; c < w + 2; ++c)
    adjoint_plan_.destination[size_t(c)] = padded_source(c - 1, w, options_.mode_w);
  adjoint_plan_.accumulate.front() = adjoint_plan_.accumulate.back() = 1;
}

void Conv2d::check_input(const Shape& input) const {
  const Conv2dOptions& o = options_;
  if (input.c != in_) {
    throw Error(weight.name + ": input has " + std::to_string(input.c) +
                " channels, the layer takes " + std::to_string(in_));
  }
  if (input.h + 2 * o.pad_h < extent(o.kernel_h, o.dilation_h) ||
      input.w + 2 * o.pad_w < extent(o.kernel_w, o.dilation_w) || input.n < 1) {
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
  const int rows = band_rows(k, output_.w, output_.h, input.n);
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
          padded_source(x * o.stride_w - o.pad_w + kx * o.dilation_w, input.w, o.mode_w);
    }
  }
  // Per kernel column, the output columns whose input column is c·stride − pad + kx·dilation,
  // inside the input (stride 1 only): those copy/add as one contiguous run.
  interior_.assign(size_t(o.kernel_w), {0, 0});
  if (o.stride_w == 1) {
    for (int kx = 0; kx < o.kernel_w; ++kx) {
      const int begin = std::clamp(o.pad_w - kx * o.dilation_w, 0, output_.w);
      const int end = std::clamp(input.w + o.pad_w - kx * o.dilation_w, begin, output_.w);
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
          const int sy = padded_source(
              (band.first_row + r) * o.stride_h - o.pad_h + ky * o.dilation_h, x.h(), o.mode_h);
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
          const int sy = padded_source(
              (band.first_row + r) * o.stride_h - o.pad_h + ky * o.dilation_h, input.h, o.mode_h);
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

void Conv2d::forward(const Tensor& x, Tensor& y, const WinogradEpilogue* epilogue) {
  check_input(x.shape());
  if (epilogue && !fuses_epilogue(x.shape()))
    throw Error(weight.name + ": an epilogue needs a Winograd layer without bias");
  input_ = &x;
  if (space_to_depth_applies(options_)) {
    output_ = output_shape(x.shape());
    if (!depth_conv_) {
      depth_conv_ = std::make_unique<Conv2d>(weight.name + " (stride-1 form)",
                                             in_ * options_.stride_h * options_.stride_w, out_,
                                             space_to_depth_options(options_));
    }
    space_to_depth_weight(weight.value, options_, depth_conv_->weight.value);
    if (options_.bias) depth_conv_->bias.value = bias.value;
    space_to_depth(x, options_, output_.h, output_.w, depth_input_);
    depth_conv_->forward(depth_input_, y);
    return;
  }
  plan_bands(x.shape());
  y.resize(output_);
  if (uses_winograd(x.shape())) {
    plan_winograd(x.shape());
    winograd_forward_.set_kernel(weight.value, false, precision_);
    winograd_forward_.correlate(x, forward_plan_, y, epilogue);
    if (options_.bias) {
      for (int b = 0; b < y.n(); ++b)
        Eigen::Map<MatrixXfR>(y.sample(b), out_, y.plane_size()).colwise() += bias.value.flat();
    }
    return;
  }
  if (narrow_conv2d_applies(options_, out_)) {
    narrow_conv2d(x, weight.value, options_.bias ? bias.value.data() : nullptr, options_, y);
    return;
  }
  const Eigen::Index k = weight.value.sample_size();
  const Eigen::Index plane = Eigen::Index(output_.h) * output_.w;
  const Eigen::Index input_plane = x.plane_size();
  const Eigen::Map<const MatrixXfR> w(weight.value.data(), out_, k);
  const bool pointwise = is_pointwise();
  const bool bf16 = precision_ == Precision::bf16;
  if (bf16) packed_weight_.update(weight.value.data(), out_, int(k), int(k));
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
    band_product(w, bf16 ? &packed_weight_ : nullptr, columns, stride, work.packed_columns, out);
    if (options_.bias) out.colwise() += bias.value.flat();
  }
}

Conv2d::TapLists Conv2d::tap_lists(int input_size, int output_size, int kernel, int pad,
                                   PaddingMode mode) {
  // Output o reads the padded position o + t through tap t; that position is input i (or zero).
  std::vector<std::vector<int>> lists(size_t(kernel) * input_size);
  for (int p = 0; p < output_size + kernel - 1; ++p) {
    const int i = padded_source(p - pad, input_size, mode);
    if (i < 0) continue;
    for (int t = 0; t < kernel; ++t) {
      const int o = p - t;
      if (o >= 0 && o < output_size) lists[size_t(t) * input_size + i].push_back(o);
    }
  }
  TapLists taps;
  taps.offsets.reserve(lists.size() + 1);
  taps.offsets.push_back(0);
  for (const std::vector<int>& list : lists) {
    taps.sources.insert(taps.sources.end(), list.begin(), list.end());
    taps.offsets.push_back(int(taps.sources.size()));
  }
  taps.interior.assign(size_t(kernel), {0, 0});
  for (int t = 0; t < kernel; ++t) {
    const auto plain = [&](int i) {
      const std::vector<int>& list = lists[size_t(t) * input_size + i];
      return list.size() == 1 && list[0] == i + pad - t;
    };
    int begin = 0;
    while (begin < input_size && !plain(begin)) ++begin;
    int end = begin;
    while (end < input_size && plain(end)) ++end;
    taps.interior[size_t(t)] = {begin, end};
  }
  return taps;
}

void Conv2d::plan_input_gradient(const Shape& input) {
  const Conv2dOptions& o = options_;
  const Eigen::Index k = Eigen::Index(out_) * o.kernel_h * o.kernel_w;
  if (input.h != planned_input_.h || input.w != planned_input_.w) {
    row_taps_ = tap_lists(input.h, output_.h, o.kernel_h, o.pad_h, o.mode_h);
    column_taps_ = tap_lists(input.w, output_.w, o.kernel_w, o.pad_w, o.mode_w);
  }
  if (input != planned_input_) {
    const int rows = band_rows(k, input.w, input.h, input.n);
    input_bands_.clear();
    for (int b = 0; b < input.n; ++b) {
      for (int y = 0; y < input.h; y += rows)
        input_bands_.push_back({b, y, std::min(rows, input.h - y)});
    }
    planned_input_ = input;
  }
  // The kernel as in × (out·kh·kw), again each call: the weights may have changed.
  const Eigen::Index taps = Eigen::Index(o.kernel_h) * o.kernel_w;
  transposed_weight_.resize(in_, k);
  const float* w = weight.value.data();
  for (int co = 0; co < out_; ++co) {
    for (int ci = 0; ci < in_; ++ci) {
      const float* source = w + (Eigen::Index(co) * in_ + ci) * taps;
      std::copy(source, source + taps, transposed_weight_.row(ci).data() + co * taps);
    }
  }
}

void Conv2d::gather_output_gradient(const Tensor& dy, const Band& band, float* columns) const {
  const Conv2dOptions& o = options_;
  const int width = planned_input_.w, height = planned_input_.h, wo = output_.w;
  const Eigen::Index band_size = Eigen::Index(band.rows) * width;
  for (int co = 0; co < out_; ++co) {
    const float* plane = dy.plane(band.sample, co);
    for (int ky = 0; ky < o.kernel_h; ++ky) {
      for (int kx = 0; kx < o.kernel_w; ++kx) {
        float* row = columns + (Eigen::Index(co * o.kernel_h + ky) * o.kernel_w + kx) * band_size;
        const int* column_offsets = column_taps_.offsets.data() + size_t(kx) * width;
        const auto [begin, end] = column_taps_.interior[size_t(kx)];
        const int shift = o.pad_w - kx;  // interior column c reads output column c + shift
        for (int r = 0; r < band.rows; ++r, row += width) {
          const size_t entry = size_t(ky) * height + size_t(band.first_row + r);
          const int first = row_taps_.offsets[entry], last = row_taps_.offsets[entry + 1];
          if (first == last) {
            std::fill(row, row + width, 0.0f);
            continue;
          }
          for (int m = first; m < last; ++m) {
            const float* in = plane + Eigen::Index(row_taps_.sources[size_t(m)]) * wo;
            const auto border = [&](int c) {
              float sum = 0.0f;
              for (int q = column_offsets[c]; q < column_offsets[c + 1]; ++q)
                sum += in[column_taps_.sources[size_t(q)]];
              return sum;
            };
            if (m == first) {
              for (int c = 0; c < begin; ++c) row[c] = border(c);
              if (end > begin)
                std::memcpy(row + begin, in + begin + shift, sizeof(float) * size_t(end - begin));
              for (int c = std::max(begin, end); c < width; ++c) row[c] = border(c);
            } else {
              for (int c = 0; c < begin; ++c) row[c] += border(c);
              if (end > begin) {
                Eigen::Map<Eigen::ArrayXf>(row + begin, end - begin) +=
                    Eigen::Map<const Eigen::ArrayXf>(in + begin + shift, end - begin);
              }
              for (int c = std::max(begin, end); c < width; ++c) row[c] += border(c);
            }
          }
        }
      }
    }
  }
}

void Conv2d::input_gradient_gather(const Tensor& dy, Tensor& dx) {
  plan_input_gradient(input_->shape());
  const Conv2dOptions& o = options_;
  const Eigen::Index k = Eigen::Index(out_) * o.kernel_h * o.kernel_w;
  const Eigen::Index plane = input_->plane_size(),
                     output_plane = Eigen::Index(output_.h) * output_.w;
  const bool pointwise = is_pointwise();
  const int threads = int(workspaces_.size());
  const bool bf16 = precision_ == Precision::bf16;
  if (bf16) packed_transposed_weight_.update(transposed_weight_.data(), in_, int(k), int(k));
  // Too few bands to share out: one at a time, Eigen's own threads split each fp32 product.
#pragma omp parallel for schedule(static) if (int(input_bands_.size()) >= threads)
  for (size_t j = 0; j < input_bands_.size(); ++j) {
    const Band& band = input_bands_[j];
    const Eigen::Index size = Eigen::Index(band.rows) * planned_input_.w;
    StridedMap out(dx.plane(band.sample, 0) + Eigen::Index(band.first_row) * planned_input_.w, in_,
                   size, Eigen::OuterStride<>(plane));
    Workspace& work = workspaces_[size_t(omp_get_thread_num())];
    const float* columns = dy.plane(band.sample, 0) + Eigen::Index(band.first_row) * output_.w;
    Eigen::Index stride = output_plane;
    if (!pointwise) {
      grow(work.column_gradient, k * size);
      gather_output_gradient(dy, band, work.column_gradient.data());
      columns = work.column_gradient.data();
      stride = size;
    }
    band_product(transposed_weight_, bf16 ? &packed_transposed_weight_ : nullptr, columns, stride,
                 work.packed_columns, out);
  }
}

void Conv2d::scatter_band(const Tensor& dy, const Band& band, Workspace& work,
                          float* sample_gradient) const {
  const Eigen::Index k = weight.value.sample_size();
  const Eigen::Index size = Eigen::Index(band.rows) * output_.w;
  const Eigen::Index plane = Eigen::Index(output_.h) * output_.w;
  const ConstStridedMap upstream(
      dy.plane(band.sample, 0) + Eigen::Index(band.first_row) * output_.w, out_, size,
      Eigen::OuterStride<>(plane));
  const Eigen::Map<const MatrixXfR> w(weight.value.data(), out_, k);
  grow(work.column_gradient, k * size);
  Eigen::Map<MatrixXfR>(work.column_gradient.data(), k, size).noalias() = w.transpose() * upstream;
  scatter_columns(work.column_gradient.data(), band, sample_gradient);
}

void Conv2d::input_gradient_scatter(const Tensor& dy, Tensor& dx) {
  const int samples = input_->n();
  const int threads = int(workspaces_.size());
  if (samples >= threads) {
    // Whole samples per thread: each writes only its own sample's input gradient.
#pragma omp parallel for schedule(dynamic)
    for (int b = 0; b < samples; ++b) {
      Workspace& work = workspaces_[size_t(omp_get_thread_num())];
      float* gradient = dx.sample(b);
      std::fill(gradient, gradient + input_->sample_size(), 0.0f);
      for (int j = 0; j < bands_per_sample_; ++j)
        scatter_band(dy, bands_[size_t(b * bands_per_sample_ + j)], work, gradient);
    }
    return;
  }
  // Fewer samples than threads: the bands of a sample overlap in the input, so each thread
  // accumulates into its own copy and the copies are summed. A static schedule fixes which
  // bands each copy sums, so the result is bit-identical from run to run.
  for (int b = 0; b < samples; ++b) {
#pragma omp parallel
    {
      Workspace& work = workspaces_[size_t(omp_get_thread_num())];
      work.input_gradient.setZero(input_->sample_size());
#pragma omp for schedule(static)
      for (int j = 0; j < bands_per_sample_; ++j)
        scatter_band(dy, bands_[size_t(b * bands_per_sample_ + j)], work,
                     work.input_gradient.data());
    }
    Eigen::Map<Eigen::VectorXf> gradient(dx.sample(b), input_->sample_size());
    gradient = workspaces_[0].input_gradient;
    for (size_t t = 1; t < workspaces_.size(); ++t) gradient += workspaces_[t].input_gradient;
  }
}

void Conv2d::accumulate_weight_gradients(const Tensor& dy) {
  const Eigen::Index k = weight.value.sample_size();
  const Eigen::Index plane = Eigen::Index(output_.h) * output_.w;
  const Eigen::Index input_plane = input_->plane_size();
  for (Workspace& work : workspaces_) work.weight_gradient.setZero(out_, k);
  const bool pointwise = is_pointwise();
  // A static schedule: each thread's partial sum, and so the rounding, is the same every run.
#pragma omp parallel for schedule(static)
  for (size_t j = 0; j < bands_.size(); ++j) {
    const Band& band = bands_[j];
    Workspace& work = workspaces_[size_t(omp_get_thread_num())];
    const Eigen::Index size = Eigen::Index(band.rows) * output_.w;
    const ConstStridedMap upstream(
        dy.plane(band.sample, 0) + Eigen::Index(band.first_row) * output_.w, out_, size,
        Eigen::OuterStride<>(plane));
    if (pointwise) {
      const Eigen::Index offset = Eigen::Index(band.first_row) * input_->w();
      work.weight_gradient.noalias() +=
          upstream * ConstStridedMap(input_->plane(band.sample, 0) + offset, k, size,
                                     Eigen::OuterStride<>(input_plane))
                         .transpose();
    } else {
      gather_columns(*input_, band, work.columns.data());
      work.weight_gradient.noalias() +=
          upstream * Eigen::Map<const MatrixXfR>(work.columns.data(), k, size).transpose();
    }
  }
  Eigen::Map<MatrixXfR> dw(weight.gradient.data(), out_, k);
  for (const Workspace& work : workspaces_) dw += work.weight_gradient;
  if (options_.bias) {
    for (int b = 0; b < input_->n(); ++b) {
      bias.gradient.flat() +=
          Eigen::Map<const MatrixXfR>(dy.sample(b), out_, output_.h * output_.w).rowwise().sum();
    }
  }
}

void Conv2d::backward(const Tensor& dy, Tensor* dx, bool weight_gradients) {
  check_shape(dy, output_, weight.name + " output gradient");
  if (depth_conv_ && space_to_depth_applies(options_)) {
    if (weight_gradients) {
      depth_conv_->weight.gradient.set_zero();
      if (options_.bias) depth_conv_->bias.gradient.set_zero();
    }
    depth_conv_->backward(dy, dx ? &depth_gradient_ : nullptr, weight_gradients);
    if (weight_gradients) {
      depth_to_space_weight(depth_conv_->weight.gradient, options_, depth_weight_gradient_);
      weight.gradient.flat() += depth_weight_gradient_.flat();
      if (options_.bias) bias.gradient.flat() += depth_conv_->bias.gradient.flat();
    }
    if (dx) space_to_depth_backward(depth_gradient_, options_, input_->shape(), *dx);
    return;
  }
  if (weight_gradients) accumulate_weight_gradients(dy);
  if (!dx) return;
  dx->resize(input_->shape());
  if (uses_winograd(input_->shape())) {
    plan_winograd(input_->shape());
    winograd_adjoint_.set_kernel(weight.value, true, precision_);
    winograd_adjoint_.correlate(dy, adjoint_plan_, *dx);
  } else if (narrow_conv2d_applies(options_, out_)) {
    narrow_conv2d_backward(dy, weight.value, options_, *dx);
  } else if (narrow_conv2d_applies(options_, in_) && options_.mode_w != PaddingMode::replicate) {
    // Few input channels: the input gradient is the flipped, transposed kernel's convolution of
    // dy with the same padding (zero and circular padding are their own adjoints' padding), a
    // narrow convolution of its own, instead of a product with a column matrix of out·kh·kw rows.
    const int kh = options_.kernel_h, kw = options_.kernel_w;
    adjoint_weight_.resize(in_, out_, kh, kw);
    for (int ci = 0; ci < in_; ++ci) {
      for (int co = 0; co < out_; ++co) {
        for (int ky = 0; ky < kh; ++ky) {
          for (int kx = 0; kx < kw; ++kx)
            adjoint_weight_.at(ci, co, ky, kx) = weight.value.at(co, ci, kh - 1 - ky, kw - 1 - kx);
        }
      }
    }
    narrow_conv2d(dy, adjoint_weight_, nullptr, options_, *dx);
  } else if (options_.stride_h == 1 && options_.stride_w == 1 && !is_dilated()) {
    input_gradient_gather(dy, *dx);
  } else {
    input_gradient_scatter(dy, *dx);
  }
}

}  // namespace meshinv::nn
