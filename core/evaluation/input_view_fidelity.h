#pragma once
// How faithfully a reconstruction reproduces its photo in the input view (issue 19): the
// reconstruction rendered with its final camera and its written texture, compared with the
// pre-processed photo crop on the pixels inside BOTH masks (the render's and the photo's):
// - PSNR: 10·log10(1 / MSE) over those pixels and the three channels, colours in [0, 1]
//   (+∞ when they agree exactly);
// - SSIM (Wang et al. 2004: C1 = 0.01², C2 = 0.03², a Gaussian window of σ = 1.5 truncated to
//   11 × 11, per channel, averaged over the channels and the pixels), with the window's weights
//   restricted to the pixels inside both masks (normalised convolution), so that neither the
//   background nor the other image's silhouette enters the local statistics;
// - the mean-colour error: the mean over R, G, B of |mean render − mean photo| over those pixels,
//   in [0, 1].
// Part of meshinv::core (not meshinv::evaluation): `meshinv reconstruct` reports it too.
#include <Eigen/Core>
#include <optional>

#include "geometry/image.h"

namespace meshinv::evaluation {

inline constexpr double kSsimSigma = 1.5;
inline constexpr int kSsimRadius = 5;  // an 11 × 11 window
inline constexpr char kSsimWindow[] = "Gaussian sigma 1.5, 11x11, inside both masks";

struct InputViewFidelity {
  int pixels = 0;  // inside both masks
  double psnr = 0, ssim = 0, colour_error = 0;
  Eigen::Vector3d render_mean = Eigen::Vector3d::Zero(), photo_mean = Eigen::Vector3d::Zero();
};

// `render` and `photo`: RGB in [0, 1] (further channels ignored); masks: channel 0, inside where
// ≥ 0.5; all four the same size. Nothing when no pixel lies inside both masks. Throws
// meshinv::Error when the sizes differ or an image has fewer than 3 channels.
std::optional<InputViewFidelity> input_view_fidelity(const Image& render, const Image& render_mask,
                                                     const Image& photo, const Image& photo_mask);

}  // namespace meshinv::evaluation
