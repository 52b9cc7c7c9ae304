#include "core/nn/resize_bilinear.h"

#include <algorithm>
#include <vector>

#include "geometry/error.h"

namespace meshinv::nn {
BilinearTaps bilinear_taps(int input_size, int output_size) {
  BilinearTaps taps;
  taps.first.resize(size_t(output_size));
  taps.second.resize(size_t(output_size));
  taps.weight.resize(size_t(output_size));
  // In float, as ONNX Runtime and PyTorch compute it, so that exact positions stay exact.
  const float scale = float(input_size) / float(output_size);
  for (int o = 0; o < output_size; ++o) {
    const float source = std::clamp((float(o) + 0.5f) * scale - 0.5f, 0.0f, float(input_size - 1));
    const int first = std::min(int(source), input_size - 1);
    taps.first[size_t(o)] = first;
    taps.second[size_t(o)] = std::min(first + 1, input_size - 1);
    taps.weight[size_t(o)] = source - float(first);
  }
  return taps;
}

void resize_bilinear(const Tensor& x, int out_h, int out_w, Tensor& y) {
  if (x.h() < 1 || x.w() < 1 || out_h < 1 || out_w < 1) {
    throw Error("bilinear resize of " + x.shape().to_string() + " to " + std::to_string(out_h) +
                " × " + std::to_string(out_w) + ": empty size");
  }
  const BilinearTaps rows = bilinear_taps(x.h(), out_h), columns = bilinear_taps(x.w(), out_w);
  y.resize(x.n(), x.c(), out_h, out_w);
  const int planes = x.n() * x.c();
  const Eigen::Index work = Eigen::Index(planes) * out_h;
#pragma omp parallel for schedule(static) if (y.size() > (1 << 16))
  for (Eigen::Index t = 0; t < work; ++t) {
    const int p = int(t / out_h), i = int(t % out_h);
    const float* plane = x.data() + Eigen::Index(p) * x.plane_size();
    const float* top = plane + Eigen::Index(rows.first[size_t(i)]) * x.w();
    const float* bottom = plane + Eigen::Index(rows.second[size_t(i)]) * x.w();
    const float wy = rows.weight[size_t(i)];
    float* out = y.data() + (Eigen::Index(p) * out_h + i) * out_w;
    for (int j = 0; j < out_w; ++j) {
      const int a = columns.first[size_t(j)], b = columns.second[size_t(j)];
      const float wx = columns.weight[size_t(j)];
      const float upper = top[a] + wx * (top[b] - top[a]);
      const float lower = bottom[a] + wx * (bottom[b] - bottom[a]);
      out[j] = upper + wy * (lower - upper);
    }
  }
}

}  // namespace meshinv::nn
