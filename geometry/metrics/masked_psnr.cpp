#include "geometry/metrics/masked_psnr.h"

#include <algorithm>
#include <cmath>

#include "geometry/error.h"
#include "geometry/metrics/image_checks.h"

namespace meshinv::metrics {

double masked_psnr(const Image& a, const Image& b, const Image& region) {
  check_comparable(a, b, region);
  double sum = 0;
  long count = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      if (!(region.at(x, y, 0) > 0.5f)) continue;
      for (int c = 0; c < a.channels; ++c) {
        const double d = double(a.at(x, y, c)) - double(b.at(x, y, c));
        sum += d * d;
      }
      count += a.channels;
    }
  }
  if (count == 0) throw Error("PSNR: the region has no pixel");
  return 10.0 * std::log10(1.0 / std::max(sum / double(count), kMinimumMse));
}

}  // namespace meshinv::metrics
