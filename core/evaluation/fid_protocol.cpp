#include "core/evaluation/fid_protocol.h"

#include <algorithm>
#include <string>

#include "core/evaluation/frechet_distance.h"
#include "geometry/error.h"

namespace meshinv::evaluation {

namespace {

// RGB in [0, 1] of `image` (in [−1, 1] when `signed_range`) times channel 0 of `mask`.
Image masked_picture(const Image& image, const Image& mask, bool signed_range) {
  Image out(image.width, image.height, 3);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      for (int c = 0; c < 3; ++c) {
        const float v = signed_range ? image.at(x, y, c) / 2.0f + 0.5f : image.at(x, y, c);
        out.at(x, y, c) = v * mask.at(x, y, 0);
      }
    }
  }
  return out;
}

int azimuth_of_view(int view) { return 360 * view / kFidViews; }

// The rows of `item_features` for the views whose azimuth `keep` accepts, from `first_row` on.
template <class Keep>
void append_views(const Eigen::MatrixXf& item_features, int first_row, Keep keep,
                  std::vector<Eigen::VectorXd>& rows) {
  for (int v = 0; v < kFidViews; ++v) {
    if (keep(azimuth_of_view(v))) {
      rows.push_back(item_features.row(first_row + v).transpose().cast<double>());
    }
  }
}

Eigen::MatrixXd stack(const std::vector<Eigen::VectorXd>& rows) {
  Eigen::MatrixXd m(Eigen::Index(rows.size()), rows.front().size());
  for (size_t r = 0; r < rows.size(); ++r) m.row(Eigen::Index(r)) = rows[r].transpose();
  return m;
}

template <class Keep>
double views_fid(const std::vector<Eigen::MatrixXf>& items, Keep keep) {
  std::vector<Eigen::VectorXd> reconstructions, assets;
  for (const Eigen::MatrixXf& f : items) {
    append_views(f, kFidFirstViewRow, keep, reconstructions);
    append_views(f, kFidFirstViewRow + kFidViews, keep, assets);
  }
  return frechet_distance(stack(reconstructions), stack(assets));
}

}  // namespace

std::vector<Image> fid_pictures(const inversion::InversionResult& result,
                                const NovelViewComparison& views) {
  if (int(views.reconstruction_pictures.size()) != kFidViews ||
      int(views.reference_pictures.size()) != kFidViews) {
    throw Error("FID needs the " + std::to_string(kFidViews) + " turntable views, got " +
                std::to_string(views.reconstruction_pictures.size()));
  }
  std::vector<Image> pictures = {masked_picture(result.input.image, result.input.mask, false),
                                 masked_picture(result.rendered_image, result.rendered_mask, true)};
  pictures.insert(pictures.end(), views.reconstruction_pictures.begin(),
                  views.reconstruction_pictures.end());
  pictures.insert(pictures.end(), views.reference_pictures.begin(), views.reference_pictures.end());
  return pictures;
}

FidScores fid_scores(const std::vector<Eigen::MatrixXf>& item_features) {
  if (item_features.size() < 2) {
    throw Error("FID needs at least 2 items with Inception features, got " +
                std::to_string(item_features.size()));
  }
  std::vector<Eigen::VectorXd> predictions, inputs;
  for (const Eigen::MatrixXf& f : item_features) {
    if (f.rows() != kFidRowsPerItem) {
      throw Error("FID: an item has " + std::to_string(f.rows()) + " feature rows, expected " +
                  std::to_string(kFidRowsPerItem));
    }
    predictions.push_back(f.row(kFidPredictionRow).transpose().cast<double>());
    inputs.push_back(f.row(kFidInputRow).transpose().cast<double>());
  }
  FidScores s;
  s.items = int(item_features.size());
  s.fid_1 = frechet_distance(stack(predictions), stack(inputs));
  s.fid_12 = views_fid(item_features, [](int) { return true; });
  s.fid_10 = views_fid(item_features, [](int azimuth) {
    return std::find(std::begin(kFidSideAzimuths), std::end(kFidSideAzimuths), azimuth) ==
           std::end(kFidSideAzimuths);
  });
  s.fid_10_reference_filter =
      views_fid(item_features, [](int azimuth) { return azimuth != kFidReferenceFilterAzimuth; });
  return s;
}

}  // namespace meshinv::evaluation
