#include "core/evaluation/input_view_fidelity.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "geometry/error.h"

namespace meshinv::evaluation {
namespace {

constexpr double kSsimC1 = 0.01 * 0.01;  // (K1·L)², L = 1
constexpr double kSsimC2 = 0.03 * 0.03;  // (K2·L)²

std::vector<double> gaussian_taps() {
  std::vector<double> taps(2 * kSsimRadius + 1);
  double sum = 0;
  for (int k = -kSsimRadius; k <= kSsimRadius; ++k) {
    sum += taps[size_t(k + kSsimRadius)] = std::exp(-0.5 * k * k / (kSsimSigma * kSsimSigma));
  }
  for (double& t : taps) t /= sum;
  return taps;
}

// The separable Gaussian window applied to `field` (width × height), zero beyond the border.
std::vector<double> blur(const std::vector<double>& field, int width, int height) {
  static const std::vector<double> taps = gaussian_taps();
  std::vector<double> rows(field.size(), 0.0), out(field.size(), 0.0);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      double sum = 0;
      for (int k = -kSsimRadius; k <= kSsimRadius; ++k) {
        const int xx = x + k;
        if (xx >= 0 && xx < width)
          sum += taps[size_t(k + kSsimRadius)] * field[size_t(y) * width + xx];
      }
      rows[size_t(y) * width + x] = sum;
    }
  }
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      double sum = 0;
      for (int k = -kSsimRadius; k <= kSsimRadius; ++k) {
        const int yy = y + k;
        if (yy >= 0 && yy < height)
          sum += taps[size_t(k + kSsimRadius)] * rows[size_t(yy) * width + x];
      }
      out[size_t(y) * width + x] = sum;
    }
  }
  return out;
}

// Mean SSIM of channel `c` over the pixels where `inside` is 1, the local statistics weighted by
// the window times `inside`.
double masked_ssim(const Image& a, const Image& b, int c, const std::vector<double>& inside,
                   const std::vector<double>& weight) {
  const int w = a.width, h = a.height;
  const size_t n = size_t(w) * h;
  std::vector<double> ma(n), mb(n), maa(n), mbb(n), mab(n);
  for (size_t i = 0; i < n; ++i) {
    const double x = a.pixels[i * a.channels + c], y = b.pixels[i * b.channels + c];
    ma[i] = inside[i] * x;
    mb[i] = inside[i] * y;
    maa[i] = inside[i] * x * x;
    mbb[i] = inside[i] * y * y;
    mab[i] = inside[i] * x * y;
  }
  ma = blur(ma, w, h), mb = blur(mb, w, h), maa = blur(maa, w, h), mbb = blur(mbb, w, h),
  mab = blur(mab, w, h);
  double sum = 0, count = 0;
  for (size_t i = 0; i < n; ++i) {
    if (inside[i] == 0) continue;
    // weight[i] > 0: the window's centre tap is inside.
    const double mx = ma[i] / weight[i], my = mb[i] / weight[i];
    const double vx = std::max(0.0, maa[i] / weight[i] - mx * mx);
    const double vy = std::max(0.0, mbb[i] / weight[i] - my * my);
    const double cxy = mab[i] / weight[i] - mx * my;
    sum += ((2 * mx * my + kSsimC1) * (2 * cxy + kSsimC2)) /
           ((mx * mx + my * my + kSsimC1) * (vx + vy + kSsimC2));
    count += 1;
  }
  return sum / count;
}

// The pixels of `image`'s first three channels in the box from (x0, y0), width × height.
Image crop(const Image& image, int x0, int y0, int width, int height) {
  Image out(width, height, 3);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      for (int c = 0; c < 3; ++c) out.at(x, y, c) = image.at(x0 + x, y0 + y, c);
    }
  }
  return out;
}

}  // namespace

std::optional<InputViewFidelity> input_view_fidelity(const Image& render, const Image& render_mask,
                                                     const Image& photo, const Image& photo_mask) {
  for (const Image* image : {&render_mask, &photo, &photo_mask}) {
    if (image->width != render.width || image->height != render.height) {
      throw Error("input-view fidelity: the render, the photo and their masks differ in size");
    }
  }
  if (render.channels < 3 || photo.channels < 3 || render_mask.channels < 1 ||
      photo_mask.channels < 1) {
    throw Error("input-view fidelity: the render and the photo need 3 channels, masks 1");
  }
  const size_t n = size_t(render.width) * render.height;
  std::vector<double> inside(n, 0.0);
  InputViewFidelity f;
  double squared = 0;
  int x0 = render.width, y0 = render.height, x1 = -1, y1 = -1;  // the inside's bounding box
  for (size_t i = 0; i < n; ++i) {
    if (render_mask.pixels[i * render_mask.channels] < 0.5f ||
        photo_mask.pixels[i * photo_mask.channels] < 0.5f) {
      continue;
    }
    inside[i] = 1;
    f.pixels += 1;
    const int x = int(i % size_t(render.width)), y = int(i / size_t(render.width));
    x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
    for (int c = 0; c < 3; ++c) {
      const double r = render.pixels[i * render.channels + c];
      const double p = photo.pixels[i * photo.channels + c];
      squared += (r - p) * (r - p);
      f.render_mean[c] += r;
      f.photo_mean[c] += p;
    }
  }
  if (f.pixels == 0) return std::nullopt;
  f.render_mean /= f.pixels;
  f.photo_mean /= f.pixels;
  f.colour_error = (f.render_mean - f.photo_mean).cwiseAbs().mean();
  const double mse = squared / (3.0 * f.pixels);
  f.psnr = mse > 0 ? 10 * std::log10(1 / mse) : std::numeric_limits<double>::infinity();
  // The windows' weights vanish outside, so the inside's bounding box gives the same sums at a
  // fraction of the cost.
  const int width = x1 - x0 + 1, height = y1 - y0 + 1;
  std::vector<double> boxed(size_t(width) * height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      boxed[size_t(y) * width + x] = inside[size_t(y0 + y) * render.width + x0 + x];
    }
  }
  const Image r = crop(render, x0, y0, width, height), p = crop(photo, x0, y0, width, height);
  const std::vector<double> weight = blur(boxed, width, height);
  for (int c = 0; c < 3; ++c) f.ssim += masked_ssim(r, p, c, boxed, weight) / 3;
  return f;
}

}  // namespace meshinv::evaluation
