#include "core/evaluation/fid_protocol.h"

#include <doctest/doctest.h>

#include <random>

#include "core/evaluation/frechet_distance.h"
#include "geometry/error.h"

using namespace meshinv;
using namespace meshinv::evaluation;

namespace {

constexpr int kDimensions = 16;

// An item's feature rows: each row filled with a distinct pseudo-random pattern, so that every
// set a FID takes is recognisable by its rows.
Eigen::MatrixXf item_features(unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> normal;
  Eigen::MatrixXf f(kFidRowsPerItem, kDimensions);
  for (Eigen::Index k = 0; k < f.size(); ++k) f.data()[k] = normal(rng);
  return f;
}

// The rows `rows` of every item stacked.
Eigen::MatrixXd rows_of(const std::vector<Eigen::MatrixXf>& items, const std::vector<int>& rows) {
  Eigen::MatrixXd m(Eigen::Index(items.size() * rows.size()), kDimensions);
  Eigen::Index r = 0;
  for (const Eigen::MatrixXf& f : items) {
    for (const int row : rows) m.row(r++) = f.row(row).cast<double>();
  }
  return m;
}

std::vector<int> view_rows(int first, const std::vector<int>& dropped_azimuths) {
  std::vector<int> rows;
  for (int v = 0; v < kFidViews; ++v) {
    if (std::find(dropped_azimuths.begin(), dropped_azimuths.end(), 30 * v) ==
        dropped_azimuths.end()) {
      rows.push_back(first + v);
    }
  }
  return rows;
}

}  // namespace

TEST_CASE("unit: FID_1, FID_10 and FID_12 pool the right rows of each item") {
  const std::vector<Eigen::MatrixXf> items = {item_features(1), item_features(2), item_features(3)};
  const FidScores s = fid_scores(items);
  CHECK(s.items == 3);
  CHECK(s.fid_1 == doctest::Approx(frechet_distance(rows_of(items, {kFidPredictionRow}),
                                                    rows_of(items, {kFidInputRow}))));
  const int assets = kFidFirstViewRow + kFidViews;
  CHECK(s.fid_12 ==
        doctest::Approx(frechet_distance(rows_of(items, view_rows(kFidFirstViewRow, {})),
                                         rows_of(items, view_rows(assets, {})))));
  // 10 views: 90° and 270° (views 3 and 9) left out; the reference's filter drops only 270°.
  CHECK(view_rows(kFidFirstViewRow, {90, 270}).size() == 10);
  CHECK(s.fid_10 ==
        doctest::Approx(frechet_distance(rows_of(items, view_rows(kFidFirstViewRow, {90, 270})),
                                         rows_of(items, view_rows(assets, {90, 270})))));
  CHECK(s.fid_10_reference_filter ==
        doctest::Approx(frechet_distance(rows_of(items, view_rows(kFidFirstViewRow, {270})),
                                         rows_of(items, view_rows(assets, {270})))));
  CHECK(s.fid_10 != doctest::Approx(s.fid_12));
  CHECK(s.fid_10 != doctest::Approx(s.fid_10_reference_filter));

  // Reconstruction views equal to the asset views: FID_12 is 0.
  std::vector<Eigen::MatrixXf> perfect = items;
  for (Eigen::MatrixXf& f : perfect) {
    f.block(assets, 0, kFidViews, kDimensions) =
        f.block(kFidFirstViewRow, 0, kFidViews, kDimensions);
  }
  CHECK(fid_scores(perfect).fid_12 == doctest::Approx(0.0).scale(1.0).epsilon(1e-9));
}

TEST_CASE("unit: FID needs two items of 26 feature rows") {
  CHECK_THROWS_AS(fid_scores({item_features(1)}), Error);
  CHECK_THROWS_AS(fid_scores({item_features(1), Eigen::MatrixXf::Zero(3, kDimensions)}), Error);
}

TEST_CASE("unit: the FID pictures are the masked input, the masked prediction and the views") {
  inversion::InversionResult result;
  result.input.image = Image(4, 4, 3);
  result.input.mask = Image(4, 4, 1);
  result.rendered_image = Image(4, 4, 3);
  result.rendered_mask = Image(4, 4, 1);
  for (float& v : result.input.image.pixels) v = 0.8f;
  for (float& v : result.rendered_image.pixels) v = -0.5f;  // [−1, 1]: 0.25 in [0, 1]
  result.input.mask.at(1, 2, 0) = 1;
  result.rendered_mask.at(3, 0, 0) = 1;
  NovelViewComparison views;
  for (int v = 0; v < kFidViews; ++v) {
    views.reconstruction_pictures.emplace_back(4, 4, 3);
    views.reference_pictures.emplace_back(4, 4, 3);
    views.reference_pictures.back().pixels[0] = float(v);
  }
  const std::vector<Image> pictures = fid_pictures(result, views);
  REQUIRE(int(pictures.size()) == kFidRowsPerItem);
  CHECK(pictures[kFidInputRow].at(1, 2, 1) == doctest::Approx(0.8f));
  CHECK(pictures[kFidInputRow].at(0, 0, 1) == 0.0f);  // black background
  CHECK(pictures[kFidPredictionRow].at(3, 0, 2) == doctest::Approx(0.25f));
  CHECK(pictures[kFidPredictionRow].at(1, 2, 0) == 0.0f);
  CHECK(pictures[kFidFirstViewRow + kFidViews + 5].pixels[0] == 5.0f);
  views.reference_pictures.pop_back();
  CHECK_THROWS_AS(fid_pictures(result, views), Error);
}
