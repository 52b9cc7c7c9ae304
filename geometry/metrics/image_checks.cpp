#include "geometry/metrics/image_checks.h"

#include <string>

#include "geometry/error.h"

namespace meshinv::metrics {
namespace {

std::string shape(const Image& image) {
  return std::to_string(image.width) + "x" + std::to_string(image.height) + "x" +
         std::to_string(image.channels);
}

}  // namespace

void check_comparable(const Image& a, const Image& b, const Image& region) {
  if (a.width != b.width || a.height != b.height || a.channels != b.channels) {
    throw Error("cannot compare images of different shapes (" + shape(a) + " and " + shape(b) +
                ")");
  }
  if (a.pixels.empty()) throw Error("cannot compare empty images");
  if (region.width != a.width || region.height != a.height || region.channels != 1) {
    throw Error("the region must be a one-channel " + std::to_string(a.width) + "x" +
                std::to_string(a.height) + " image, got " + shape(region));
  }
}

}  // namespace meshinv::metrics
