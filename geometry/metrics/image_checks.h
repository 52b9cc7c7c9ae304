#pragma once
// The input checks shared by the image comparisons (masked PSNR, SSIM).
#include "geometry/image.h"

namespace meshinv::metrics {

// Throws meshinv::Error when `a` and `b` differ in size or channels, are empty, or `region` is
// not a one-channel image of their size.
void check_comparable(const Image& a, const Image& b, const Image& region);

}  // namespace meshinv::metrics
