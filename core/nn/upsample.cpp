#include "core/nn/upsample.h"

#include "geometry/error.h"

namespace meshinv::nn {

void upsample_nearest2x(const Tensor& x, Tensor& y) {
  const int h = x.h(), w = x.w();
  y.resize(x.n(), x.c(), 2 * h, 2 * w);
  const int planes = x.n() * x.c();
#pragma omp parallel for schedule(static) if (x.size() > (1 << 16))
  for (int p = 0; p < planes; ++p) {
    const float* in = x.data() + Eigen::Index(p) * h * w;
    float* out = y.data() + Eigen::Index(p) * 4 * h * w;
    for (int i = 0; i < h; ++i) {
      float* row = out + Eigen::Index(2 * i) * 2 * w;
      for (int j = 0; j < w; ++j) row[2 * j] = row[2 * j + 1] = in[Eigen::Index(i) * w + j];
      std::copy(row, row + 2 * w, row + 2 * w);
    }
  }
}

void upsample_nearest2x_backward(const Tensor& dy, Tensor& dx) {
  if (dy.h() % 2 != 0 || dy.w() % 2 != 0) {
    throw Error("upsampling gradient: odd size " + dy.shape().to_string());
  }
  const int h = dy.h() / 2, w = dy.w() / 2;
  dx.resize(dy.n(), dy.c(), h, w);
  const int planes = dy.n() * dy.c();
#pragma omp parallel for schedule(static) if (dy.size() > (1 << 16))
  for (int p = 0; p < planes; ++p) {
    const float* in = dy.data() + Eigen::Index(p) * 4 * h * w;
    float* out = dx.data() + Eigen::Index(p) * h * w;
    for (int i = 0; i < h; ++i) {
      const float* top = in + Eigen::Index(2 * i) * 2 * w;
      const float* bottom = top + 2 * w;
      for (int j = 0; j < w; ++j) {
        out[Eigen::Index(i) * w + j] =
            top[2 * j] + top[2 * j + 1] + bottom[2 * j] + bottom[2 * j + 1];
      }
    }
  }
}

}  // namespace meshinv::nn
