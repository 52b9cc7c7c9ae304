#include "core/nn/narrow_conv2d.h"

#include <omp.h>

#include <algorithm>
#include <cstring>
#include <vector>

#include "core/nn/padding.h"

namespace meshinv::nn {
namespace {

// Above this many output channels the im2col product is compute bound again (bench:
// generator_bench BM_Conv).
constexpr int kMaxNarrowOutputs = 4;

// Padded x column t (t < W + 2p) → x column, −1 for a zero.
std::vector<int> padded_columns(int width, int pad, PaddingMode mode) {
  std::vector<int> columns(size_t(width + 2 * pad));
  for (int t = 0; t < width + 2 * pad; ++t)
    columns[size_t(t)] = padded_source(t - pad, width, mode);
  return columns;
}

// out[t] = in[columns[t]] (0 where −1), the interior as one copy.
void gather_row(const float* in, const std::vector<int>& columns, int pad, int width, float* out) {
  for (int t = 0; t < pad; ++t) out[t] = columns[size_t(t)] >= 0 ? in[columns[size_t(t)]] : 0.0f;
  std::memcpy(out + pad, in, sizeof(float) * size_t(width));
  for (int t = pad + width; t < width + 2 * pad; ++t)
    out[t] = columns[size_t(t)] >= 0 ? in[columns[size_t(t)]] : 0.0f;
}

// acc[j] += Σ_e taps[e] · row[j + e] for j < count.
template <int K>
inline void add_taps(const float* taps, const float* row, int count, float* acc) {
  float t[K];
  for (int e = 0; e < K; ++e) t[e] = taps[e];
  for (int j = 0; j < count; ++j) {
    float sum = acc[j];
    for (int e = 0; e < K; ++e) sum += t[e] * row[j + e];
    acc[j] = sum;
  }
}

template <int K>
void forward(const Tensor& x, const Tensor& weight, const float* bias, PaddingMode mode_w,
             Tensor& y) {
  constexpr int p = K / 2;
  const int h = x.h(), w = x.w(), channels = x.c(), outs = weight.n();
  const std::vector<int> columns = padded_columns(w, p, mode_w);
#pragma omp parallel
  {
    std::vector<float> padded(size_t(w + 2 * p)), acc(size_t(outs) * w);
#pragma omp for schedule(static)
    for (int task = 0; task < x.n() * h; ++task) {
      const int b = task / h, i = task % h;
      for (int o = 0; o < outs; ++o)
        std::fill(acc.begin() + o * w, acc.begin() + (o + 1) * w, bias ? bias[o] : 0.0f);
      for (int c = 0; c < channels; ++c) {
        for (int a = 0; a < K; ++a) {
          const int source = i + a - p;
          if (source < 0 || source >= h) continue;
          gather_row(x.plane(b, c) + Eigen::Index(source) * w, columns, p, w, padded.data());
          for (int o = 0; o < outs; ++o) {
            const float* taps = weight.data() + ((Eigen::Index(o) * channels + c) * K + a) * K;
            add_taps<K>(taps, padded.data(), w, acc.data() + Eigen::Index(o) * w);
          }
        }
      }
      for (int o = 0; o < outs; ++o) {
        std::copy(acc.begin() + o * w, acc.begin() + (o + 1) * w,
                  y.plane(b, o) + Eigen::Index(i) * w);
      }
    }
  }
}

template <int K>
void backward(const Tensor& dy, const Tensor& weight, PaddingMode mode_w, Tensor& dx) {
  constexpr int p = K / 2;
  const int h = dy.h(), w = dy.w(), channels = weight.c(), outs = weight.n();
  const int padded_w = w + 2 * p;  // gradient of the padded x row
  const int row_w = padded_w + K - 1;
  const std::vector<int> columns = padded_columns(w, p, mode_w);
#pragma omp parallel
  {
    // dy rows zero-padded by K − 1 columns each side, one per (output channel, kernel row), and
    // the flipped taps: gradient[t] = Σ_{o,a,e} g(o, c, a, K−1−e) · dy(o, i + p − a, t − K + 1 +
    // e).
    std::vector<float> rows(size_t(outs) * K * row_w, 0.0f), gradient(size_t(padded_w), 0.0f);
    std::vector<char> present(size_t(outs) * K);
#pragma omp for schedule(static)
    for (int task = 0; task < dy.n() * h; ++task) {
      const int b = task / h, i = task % h;
      for (int o = 0; o < outs; ++o) {
        for (int a = 0; a < K; ++a) {
          const int source = i + p - a;
          present[size_t(o * K + a)] = source >= 0 && source < h;
          if (!present[size_t(o * K + a)]) continue;
          std::memcpy(rows.data() + size_t(o * K + a) * row_w + K - 1,
                      dy.plane(b, o) + Eigen::Index(source) * w, sizeof(float) * size_t(w));
        }
      }
      for (int c = 0; c < channels; ++c) {
        std::fill(gradient.begin(), gradient.end(), 0.0f);
        for (int o = 0; o < outs; ++o) {
          for (int a = 0; a < K; ++a) {
            if (!present[size_t(o * K + a)]) continue;
            const float* taps = weight.data() + ((Eigen::Index(o) * channels + c) * K + a) * K;
            float flipped[K];
            for (int e = 0; e < K; ++e) flipped[e] = taps[K - 1 - e];
            add_taps<K>(flipped, rows.data() + size_t(o * K + a) * row_w, padded_w,
                        gradient.data());
          }
        }
        float* out = dx.plane(b, c) + Eigen::Index(i) * w;
        std::copy(gradient.begin() + p, gradient.begin() + p + w, out);
        for (int t = 0; t < padded_w; ++t) {
          if (t >= p && t < p + w) continue;
          if (columns[size_t(t)] >= 0) out[columns[size_t(t)]] += gradient[size_t(t)];
        }
      }
    }
  }
}

}  // namespace

bool narrow_conv2d_applies(const Conv2dOptions& o, int out_channels) {
  const bool odd_square = o.kernel_h == o.kernel_w && (o.kernel_h == 3 || o.kernel_h == 5);
  return odd_square && o.dilation_h == 1 && o.dilation_w == 1 && o.stride_h == 1 &&
         o.stride_w == 1 && o.pad_h == o.kernel_h / 2 && o.pad_w == o.kernel_w / 2 &&
         o.mode_h == PaddingMode::zeros && out_channels <= kMaxNarrowOutputs;
}

void narrow_conv2d(const Tensor& x, const Tensor& weight, const float* bias,
                   const Conv2dOptions& options, Tensor& y) {
  y.resize(x.n(), weight.n(), x.h(), x.w());
  if (options.kernel_h == 3) {
    forward<3>(x, weight, bias, options.mode_w, y);
  } else {
    forward<5>(x, weight, bias, options.mode_w, y);
  }
}

void narrow_conv2d_backward(const Tensor& dy, const Tensor& weight, const Conv2dOptions& options,
                            Tensor& dx) {
  dx.resize(dy.n(), weight.c(), dy.h(), dy.w());
  if (options.kernel_h == 3) {
    backward<3>(dy, weight, options.mode_w, dx);
  } else {
    backward<5>(dy, weight, options.mode_w, dx);
  }
}

}  // namespace meshinv::nn
