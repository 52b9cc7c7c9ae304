#pragma once
// Structural similarity (Wang, Bovik, Sheikh, Simoncelli 2004) of two images with values in
// [0, 1], averaged over the pixels of a region. Per channel and pixel, with Gaussian-weighted
// local statistics (window kSsimWindow × kSsimWindow, σ = kSsimSigma, clipped at the image border
// and renormalised there):
//   SSIM = ((2·μa·μb + C1)(2·σab + C2)) / ((μa² + μb² + C1)(σa² + σb² + C2)),
//   C1 = (0.01)², C2 = (0.03)²   (dynamic range 1),
// then the mean over region pixels and channels. The window sees pixels outside the region (the
// white background of the turntable pictures), as a whole-image SSIM map would.
#include "geometry/image.h"

namespace meshinv::metrics {

inline constexpr int kSsimWindow = 11;
inline constexpr double kSsimSigma = 1.5;
inline constexpr double kSsimC1 = 0.01 * 0.01;
inline constexpr double kSsimC2 = 0.03 * 0.03;

// `region`: one channel, a pixel counts where it is > 0.5. Throws meshinv::Error when sizes or
// channel counts differ or the region is empty.
double masked_ssim(const Image& a, const Image& b, const Image& region);

}  // namespace meshinv::metrics
