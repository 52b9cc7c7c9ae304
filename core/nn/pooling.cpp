#include "core/nn/pooling.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "geometry/error.h"

namespace meshinv::nn {

void average_pool(const Tensor& x, int k, Tensor& y) {
  if (k < 1 || x.h() < k || x.w() < k) {
    throw Error("average pooling: window " + std::to_string(k) + " does not fit " +
                x.shape().to_string());
  }
  const int ho = x.h() / k, wo = x.w() / k;
  y.resize(x.n(), x.c(), ho, wo);
  const float scale = 1.0f / float(k * k);
  for (int p = 0; p < x.n() * x.c(); ++p) {
    const float* in = x.data() + Eigen::Index(p) * x.plane_size();
    float* out = y.data() + Eigen::Index(p) * ho * wo;
    for (int i = 0; i < ho; ++i) {
      for (int j = 0; j < wo; ++j) {
        float sum = 0.0f;
        for (int a = 0; a < k; ++a) {
          for (int b = 0; b < k; ++b) sum += in[Eigen::Index(i * k + a) * x.w() + j * k + b];
        }
        out[i * wo + j] = sum * scale;
      }
    }
  }
}

void average_pool_backward(const Tensor& dy, int k, const Shape& input, Tensor& dx) {
  check_shape(dy, {input.n, input.c, input.h / k, input.w / k}, "average pooling gradient");
  dx.resize(input);
  dx.set_zero();
  const float scale = 1.0f / float(k * k);
  for (int p = 0; p < input.n * input.c; ++p) {
    const float* in = dy.data() + Eigen::Index(p) * dy.plane_size();
    float* out = dx.data() + Eigen::Index(p) * dx.plane_size();
    for (int i = 0; i < dy.h(); ++i) {
      for (int j = 0; j < dy.w(); ++j) {
        const float g = in[i * dy.w() + j] * scale;
        for (int a = 0; a < k; ++a) {
          for (int b = 0; b < k; ++b) out[Eigen::Index(i * k + a) * input.w + j * k + b] = g;
        }
      }
    }
  }
}

void MaxPool2x2::forward(const Tensor& x, Tensor& y) {
  if (x.h() < 2 || x.w() < 2) throw Error("max pooling: input " + x.shape().to_string());
  input_ = x.shape();
  const int ho = x.h() / 2, wo = x.w() / 2;
  y.resize(x.n(), x.c(), ho, wo);
  argmax_.resize(size_t(y.size()));
  const int planes = x.n() * x.c();
#pragma omp parallel for schedule(static) if (x.size() > (1 << 16))
  for (int p = 0; p < planes; ++p) {
    const float* in = x.data() + Eigen::Index(p) * x.plane_size();
    float* out = y.data() + Eigen::Index(p) * ho * wo;
    int* arg = argmax_.data() + Eigen::Index(p) * ho * wo;
    for (int i = 0; i < ho; ++i) {
      for (int j = 0; j < wo; ++j) {
        int best = 2 * i * x.w() + 2 * j;
        for (const int candidate : {best + 1, best + x.w(), best + x.w() + 1}) {
          // NaN propagates as in PyTorch: a NaN candidate wins.
          if (in[candidate] > in[best] || std::isnan(in[candidate])) best = candidate;
        }
        out[i * wo + j] = in[best];
        arg[i * wo + j] = best;
      }
    }
  }
}

void MaxPool2x2::backward(const Tensor& dy, Tensor& dx) const {
  check_shape(dy, {input_.n, input_.c, input_.h / 2, input_.w / 2}, "max pooling gradient");
  dx.resize(input_);
  dx.set_zero();
  const Eigen::Index out_plane = dy.plane_size(), in_plane = dx.plane_size();
  for (Eigen::Index p = 0; p < Eigen::Index(input_.n) * input_.c; ++p) {
    for (Eigen::Index i = 0; i < out_plane; ++i) {
      dx.data()[p * in_plane + argmax_[size_t(p * out_plane + i)]] += dy.data()[p * out_plane + i];
    }
  }
}

namespace {

// Output side of a window sliding over `size` (+ padding on both sides); throws when none fits.
int pooled_size(int size, int kernel, int stride, int padding, const char* what,
                const Shape& input) {
  if (kernel < 1 || stride < 1 || padding < 0 || 2 * padding > kernel ||
      size + 2 * padding < kernel) {
    throw Error(std::string(what) + ": window " + std::to_string(kernel) + ", stride " +
                std::to_string(stride) + ", padding " + std::to_string(padding) + " does not fit " +
                input.to_string());
  }
  return (size + 2 * padding - kernel) / stride + 1;
}

}  // namespace

int pooled_windows(int size, int kernel, int stride, PoolRounding rounding) {
  if (kernel < 1 || stride < 1 || size < kernel) {
    throw Error("pooling: window " + std::to_string(kernel) + " with stride " +
                std::to_string(stride) + " does not fit an axis of " + std::to_string(size));
  }
  const int whole = (size - kernel) / stride + 1;
  if (rounding == PoolRounding::floor) return whole;
  const int any = (size - kernel + stride - 1) / stride + 1;
  return (any - 1) * stride < size ? any : any - 1;
}

void max_pool(const Tensor& x, int kernel, int stride, Tensor& y, PoolRounding rounding) {
  if (kernel < 1 || stride < 1 || x.h() < kernel || x.w() < kernel) {
    throw Error("max pooling: window " + std::to_string(kernel) + ", stride " +
                std::to_string(stride) + " does not fit " + x.shape().to_string());
  }
  const int ho = pooled_windows(x.h(), kernel, stride, rounding);
  const int wo = pooled_windows(x.w(), kernel, stride, rounding);
  y.resize(x.n(), x.c(), ho, wo);
  const int planes = x.n() * x.c();
#pragma omp parallel for schedule(static) if (x.size() > (1 << 16))
  for (int p = 0; p < planes; ++p) {
    const float* in = x.data() + Eigen::Index(p) * x.plane_size();
    float* out = y.data() + Eigen::Index(p) * ho * wo;
    for (int i = 0; i < ho; ++i) {
      const int rows = std::min(kernel, x.h() - i * stride);
      for (int j = 0; j < wo; ++j) {
        const int columns = std::min(kernel, x.w() - j * stride);
        float best = in[Eigen::Index(i * stride) * x.w() + j * stride];
        for (int a = 0; a < rows; ++a) {
          const float* row = in + Eigen::Index(i * stride + a) * x.w() + j * stride;
          for (int b = 0; b < columns; ++b) best = std::max(best, row[b]);
        }
        out[i * wo + j] = best;
      }
    }
  }
}

void padded_average_pool(const Tensor& x, int kernel, int stride, int padding, Tensor& y) {
  const int ho = pooled_size(x.h(), kernel, stride, padding, "average pooling", x.shape());
  const int wo = pooled_size(x.w(), kernel, stride, padding, "average pooling", x.shape());
  y.resize(x.n(), x.c(), ho, wo);
  const float scale = 1.0f / float(kernel * kernel);
  const int planes = x.n() * x.c();
#pragma omp parallel for schedule(static) if (x.size() > (1 << 16))
  for (int p = 0; p < planes; ++p) {
    const float* in = x.data() + Eigen::Index(p) * x.plane_size();
    float* out = y.data() + Eigen::Index(p) * ho * wo;
    for (int i = 0; i < ho; ++i) {
      const int y0 = std::max(i * stride - padding, 0);
      const int y1 = std::min(i * stride - padding + kernel, x.h());
      for (int j = 0; j < wo; ++j) {
        const int x0 = std::max(j * stride - padding, 0);
        const int x1 = std::min(j * stride - padding + kernel, x.w());
        float sum = 0.0f;
        for (int a = y0; a < y1; ++a) {
          for (int b = x0; b < x1; ++b) sum += in[Eigen::Index(a) * x.w() + b];
        }
        out[i * wo + j] = sum * scale;
      }
    }
  }
}

}  // namespace meshinv::nn
