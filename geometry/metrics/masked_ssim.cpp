#include "geometry/metrics/masked_ssim.h"

#include <array>
#include <cmath>

#include "geometry/error.h"
#include "geometry/metrics/image_checks.h"

namespace meshinv::metrics {
namespace {

constexpr int kRadius = kSsimWindow / 2;

std::array<double, kSsimWindow> gaussian_weights() {
  std::array<double, kSsimWindow> w{};
  for (int i = 0; i < kSsimWindow; ++i) {
    const double d = i - kRadius;
    w[size_t(i)] = std::exp(-d * d / (2 * kSsimSigma * kSsimSigma));
  }
  return w;
}

}  // namespace

double masked_ssim(const Image& a, const Image& b, const Image& region) {
  check_comparable(a, b, region);
  const std::array<double, kSsimWindow> w = gaussian_weights();
  double sum = 0;
  long count = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      if (!(region.at(x, y, 0) > 0.5f)) continue;
      for (int c = 0; c < a.channels; ++c) {
        double weight = 0, ma = 0, mb = 0, aa = 0, bb = 0, ab = 0;
        for (int dy = -kRadius; dy <= kRadius; ++dy) {
          const int yy = y + dy;
          if (yy < 0 || yy >= a.height) continue;
          for (int dx = -kRadius; dx <= kRadius; ++dx) {
            const int xx = x + dx;
            if (xx < 0 || xx >= a.width) continue;
            const double k = w[size_t(dy + kRadius)] * w[size_t(dx + kRadius)];
            const double va = a.at(xx, yy, c), vb = b.at(xx, yy, c);
            weight += k;
            ma += k * va;
            mb += k * vb;
            aa += k * va * va;
            bb += k * vb * vb;
            ab += k * va * vb;
          }
        }
        ma /= weight;
        mb /= weight;
        const double var_a = aa / weight - ma * ma, var_b = bb / weight - mb * mb;
        const double cov = ab / weight - ma * mb;
        sum += ((2 * ma * mb + kSsimC1) * (2 * cov + kSsimC2)) /
               ((ma * ma + mb * mb + kSsimC1) * (var_a + var_b + kSsimC2));
        ++count;
      }
    }
  }
  if (count == 0) throw Error("SSIM: the region has no pixel");
  return sum / double(count);
}

}  // namespace meshinv::metrics
