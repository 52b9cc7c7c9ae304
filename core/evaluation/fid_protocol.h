#pragma once
// FID_1, FID_10 and FID_12 of an evaluation (method-reference §8) on our data, from each item's
// Inception pool3 features (inception_features.h) of 26 pictures, in this row order:
//   0      the input: the pre-processed 256² crop × its mask, black background;
//   1      the prediction: the final render × its hard mask, black background;
//   2…13   the reconstruction's 12 turntable views (azimuth 0, 30, …, 330°), white background;
//   14…25  the asset's same 12 views (the dataset's ground truth), white background.
// The sets, each pooled over the items:
//   FID_1  predictions vs inputs (the reference's definition);
//   FID_12 the reconstructions' 12 views vs the assets' 12 views;
//   FID_10 the same without the side views at 90° and 270°, as the paper intends. The reference's
//          filter (`'_90' not in path`) misses its files' `_090` names and drops only 270°
//          (11 views, §11 quirk 7): that number is reported too, as fid_10_reference_filter.
// Where we differ from the reference on purpose: its FID_10/12 "real" statistics are CUB test
// photos on a mid-grey background against white-background renders; ours are the ground-truth
// assets' renders of the same views on the same white background, so the distance measures the
// reconstructions and not the backgrounds (§11 quirk 7).
#include <Eigen/Core>
#include <vector>

#include "core/evaluation/novel_views.h"
#include "core/inversion/inverter.h"

namespace meshinv::evaluation {

inline constexpr int kFidInputRow = 0, kFidPredictionRow = 1, kFidFirstViewRow = 2;
inline constexpr int kFidViews = 12;  // render::kTurntableViews
inline constexpr int kFidRowsPerItem = 2 + 2 * kFidViews;
// The side views FID_10 leaves out (method-reference §8), and the one the reference's filter does.
inline constexpr int kFidSideAzimuths[] = {90, 270};
inline constexpr int kFidReferenceFilterAzimuth = 270;

// The 26 pictures above (RGB in [0, 1]). Throws meshinv::Error unless `views` has the 12 views.
std::vector<Image> fid_pictures(const inversion::InversionResult& result,
                                const NovelViewComparison& views);

struct FidScores {
  int items = 0;
  double fid_1 = 0, fid_10 = 0, fid_12 = 0, fid_10_reference_filter = 0;
};

// The scores over the items' feature matrices (26 × d each). Throws meshinv::Error for fewer
// than 2 items (a set needs 2 samples for a covariance) or a matrix of another row count.
FidScores fid_scores(const std::vector<Eigen::MatrixXf>& item_features);

}  // namespace meshinv::evaluation
