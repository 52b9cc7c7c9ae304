#include "core/nn/space_to_depth.h"

#include <vector>

#include "core/nn/padding.h"

namespace meshinv::nn {
namespace {

// Per phase p < stride and stride-1 position a < size: the input index read (−1: a zero).
std::vector<int> phase_sources(int stride, int size, int input_size, int pad, PaddingMode mode) {
  std::vector<int> sources(size_t(stride) * size);
  for (int p = 0; p < stride; ++p) {
    for (int a = 0; a < size; ++a)
      sources[size_t(p) * size + a] = padded_source(stride * a + p - pad, input_size, mode);
  }
  return sources;
}

}  // namespace

bool space_to_depth_applies(const Conv2dOptions& o) {
  return (o.stride_h > 1 || o.stride_w > 1) && o.dilation_h == 1 && o.dilation_w == 1 &&
         o.kernel_h % o.stride_h == 0 && o.kernel_w % o.stride_w == 0;
}

Conv2dOptions space_to_depth_options(const Conv2dOptions& o) {
  Conv2dOptions result;
  result.kernel_h = o.kernel_h / o.stride_h;
  result.kernel_w = o.kernel_w / o.stride_w;
  result.bias = o.bias;
  return result;
}

void space_to_depth(const Tensor& x, const Conv2dOptions& o, int output_h, int output_w,
                    Tensor& depth) {
  const int sh = o.stride_h, sw = o.stride_w;
  const int ha = output_h + o.kernel_h / sh - 1, wa = output_w + o.kernel_w / sw - 1;
  const std::vector<int> rows = phase_sources(sh, ha, x.h(), o.pad_h, o.mode_h);
  const std::vector<int> columns = phase_sources(sw, wa, x.w(), o.pad_w, o.mode_w);
  depth.resize(x.n(), x.c() * sh * sw, ha, wa);
  const int planes = x.n() * x.c();
#pragma omp parallel for schedule(static) if (depth.size() > (1 << 16))
  for (int task = 0; task < planes; ++task) {
    const int b = task / x.c(), c = task % x.c();
    const float* in = x.plane(b, c);
    for (int py = 0; py < sh; ++py) {
      for (int px = 0; px < sw; ++px) {
        float* out = depth.plane(b, (c * sh + py) * sw + px);
        const int* column = columns.data() + size_t(px) * wa;
        for (int a = 0; a < ha; ++a, out += wa) {
          const int sy = rows[size_t(py) * ha + a];
          if (sy < 0) {
            std::fill(out, out + wa, 0.0f);
            continue;
          }
          const float* row = in + Eigen::Index(sy) * x.w();
          for (int j = 0; j < wa; ++j) out[j] = column[j] >= 0 ? row[column[j]] : 0.0f;
        }
      }
    }
  }
}

void space_to_depth_backward(const Tensor& depth_gradient, const Conv2dOptions& o,
                             const Shape& input, Tensor& input_gradient) {
  const int sh = o.stride_h, sw = o.stride_w;
  const int ha = depth_gradient.h(), wa = depth_gradient.w();
  const std::vector<int> rows = phase_sources(sh, ha, input.h, o.pad_h, o.mode_h);
  const std::vector<int> columns = phase_sources(sw, wa, input.w, o.pad_w, o.mode_w);
  input_gradient.resize(input);
  input_gradient.set_zero();
  const int planes = input.n * input.c;
  // One task per input plane: every entry of X that reads the plane is summed by its task alone,
  // in a fixed order.
#pragma omp parallel for schedule(static) if (input_gradient.size() > (1 << 16))
  for (int task = 0; task < planes; ++task) {
    const int b = task / input.c, c = task % input.c;
    float* out = input_gradient.plane(b, c);
    for (int py = 0; py < sh; ++py) {
      for (int px = 0; px < sw; ++px) {
        const float* in = depth_gradient.plane(b, (c * sh + py) * sw + px);
        const int* column = columns.data() + size_t(px) * wa;
        for (int a = 0; a < ha; ++a, in += wa) {
          const int sy = rows[size_t(py) * ha + a];
          if (sy < 0) continue;
          float* row = out + Eigen::Index(sy) * input.w;
          for (int j = 0; j < wa; ++j) {
            if (column[j] >= 0) row[column[j]] += in[j];
          }
        }
      }
    }
  }
}

void space_to_depth_weight(const Tensor& weight, const Conv2dOptions& o, Tensor& depth_weight) {
  const int sh = o.stride_h, sw = o.stride_w, kh = o.kernel_h / sh, kw = o.kernel_w / sw;
  depth_weight.resize(weight.n(), weight.c() * sh * sw, kh, kw);
  for (int co = 0; co < weight.n(); ++co) {
    for (int ci = 0; ci < weight.c(); ++ci) {
      for (int ky = 0; ky < o.kernel_h; ++ky) {
        for (int kx = 0; kx < o.kernel_w; ++kx) {
          depth_weight.at(co, (ci * sh + ky % sh) * sw + kx % sw, ky / sh, kx / sw) =
              weight.at(co, ci, ky, kx);
        }
      }
    }
  }
}

void depth_to_space_weight(const Tensor& depth_weight, const Conv2dOptions& o, Tensor& weight) {
  const int sh = o.stride_h, sw = o.stride_w;
  weight.resize(depth_weight.n(), depth_weight.c() / (sh * sw), o.kernel_h, o.kernel_w);
  for (int co = 0; co < weight.n(); ++co) {
    for (int ci = 0; ci < weight.c(); ++ci) {
      for (int ky = 0; ky < o.kernel_h; ++ky) {
        for (int kx = 0; kx < o.kernel_w; ++kx) {
          weight.at(co, ci, ky, kx) =
              depth_weight.at(co, (ci * sh + ky % sh) * sw + kx % sw, ky / sh, kx / sw);
        }
      }
    }
  }
}

}  // namespace meshinv::nn
