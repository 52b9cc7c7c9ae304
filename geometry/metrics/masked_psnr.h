#pragma once
// Peak signal-to-noise ratio of two images with values in [0, 1] over the pixels of a region:
//   MSE = mean over region pixels p and channels c of (A_pc − B_pc)²,  PSNR = 10·log10(1 / MSE),
// with MSE floored at kMinimumMse (identical images give kMaximumPsnr dB, not infinity).
#include "geometry/image.h"

namespace meshinv::metrics {

inline constexpr double kMinimumMse = 1e-10;
inline constexpr double kMaximumPsnr = 100.0;  // 10·log10(1 / kMinimumMse)

// `region`: one channel, a pixel counts where it is > 0.5. Throws meshinv::Error when sizes or
// channel counts differ or the region is empty.
double masked_psnr(const Image& a, const Image& b, const Image& region);

}  // namespace meshinv::metrics
