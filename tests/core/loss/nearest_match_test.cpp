#include "core/loss/nearest_match.h"

#include <doctest/doctest.h>

#include <random>

#include "geometry/error.h"

using namespace meshinv;
using namespace meshinv::loss;

namespace {

struct Points {
  Eigen::MatrixX2d positions;
  Eigen::MatrixXd attributes;
};

Points random_points(int n, int channels, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Points p{Eigen::MatrixX2d(n, 2), Eigen::MatrixXd(n, channels)};
  for (double& v : p.positions.reshaped()) v = u(rng);
  for (double& v : p.attributes.reshaped()) v = u(rng);
  return p;
}

// Brute force over the full matrix, first index on ties.
void brute_force(const Points& a, const Points& b, const WeightedCost* cost, Matches& ab,
                 Matches& ba) {
  const int na = int(a.positions.rows()), nb = int(b.positions.rows());
  ab.cost.assign(size_t(na), 1e300);
  ab.index.assign(size_t(na), -1);
  ba.cost.assign(size_t(nb), 1e300);
  ba.index.assign(size_t(nb), -1);
  for (int i = 0; i < na; ++i) {
    for (int j = 0; j < nb; ++j) {
      const double dp = (a.positions.row(i) - b.positions.row(j)).squaredNorm();
      const double c = cost ? cost->spatial_weight(dp) *
                                  ((a.attributes.row(i) - b.attributes.row(j)).squaredNorm() +
                                   cost->attribute_offset)
                            : dp;
      if (c < ab.cost[size_t(i)]) ab.cost[size_t(i)] = c, ab.index[size_t(i)] = j;
      if (c < ba.cost[size_t(j)]) ba.cost[size_t(j)] = c, ba.index[size_t(j)] = i;
    }
  }
}

void check_same(const Matches& ours, const Matches& expected) {
  REQUIRE(ours.cost.size() == expected.cost.size());
  for (size_t i = 0; i < ours.cost.size(); ++i) {
    CHECK(ours.index[i] == expected.index[i]);
    CHECK(ours.cost[i] == doctest::Approx(expected.cost[i]).epsilon(1e-12));
  }
}

const WeightedCost kCost{0.8976, 1.0, 1.0};

}  // namespace

TEST_CASE("nearest match: squared distances equal brute force in both directions") {
  std::mt19937 rng(1);
  for (const int threads : {1, 2, 3}) {
    for (const auto& [na, nb] :
         {std::pair{1, 1}, std::pair{5, 9}, std::pair{37, 101}, std::pair{482, 300}}) {
      const Points a = random_points(na, 0, rng), b = random_points(nb, 0, rng);
      Matches ab, ba, expected_ab, expected_ba;
      NearestMatcher(threads).match_squared(a.positions, b.positions, &ab, &ba);
      brute_force(a, b, nullptr, expected_ab, expected_ba);
      check_same(ab, expected_ab);
      check_same(ba, expected_ba);
    }
  }
}

TEST_CASE("nearest match: weighted cost equals brute force for colours and features") {
  std::mt19937 rng(2);
  NearestMatcher matcher(2);  // reused: buffers carry over between calls of different sizes
  for (const int channels : {3, 1, 16}) {
    for (const auto& [na, nb] : {std::pair{3, 7}, std::pair{250, 131}, std::pair{129, 517}}) {
      const Points a = random_points(na, channels, rng), b = random_points(nb, channels, rng);
      Matches ab, ba, expected_ab, expected_ba;
      matcher.match_weighted(a.positions, a.attributes, b.positions, b.attributes, kCost, &ab, &ba);
      brute_force(a, b, &kCost, expected_ab, expected_ba);
      check_same(ab, expected_ab);
      check_same(ba, expected_ba);
      Matches only_ab;
      matcher.match_weighted(a.positions, a.attributes, b.positions, b.attributes, kCost, &only_ab,
                             nullptr);
      check_same(only_ab, expected_ab);
    }
  }
}

TEST_CASE("nearest match: ties go to the first index for any thread count") {
  std::mt19937 rng(3);
  // Every point of b appears four times: the first copy must win.
  const Points base = random_points(40, 3, rng);
  Points b{Eigen::MatrixX2d(160, 2), Eigen::MatrixXd(160, 3)};
  for (int k = 0; k < 4; ++k) {
    b.positions.middleRows(40 * k, 40) = base.positions;
    b.attributes.middleRows(40 * k, 40) = base.attributes;
  }
  const Points a = random_points(90, 3, rng);
  for (const int threads : {1, 2, 4}) {
    Matches ab, ba, expected_ab, expected_ba;
    NearestMatcher(threads).match_weighted(a.positions, a.attributes, b.positions, b.attributes,
                                           kCost, &ab, &ba);
    // Rows duplicated too (b against itself): the first duplicate row wins each column.
    Matches bb, bb_back;
    NearestMatcher(threads).match_weighted(b.positions, b.attributes, b.positions, b.attributes,
                                           kCost, &bb, &bb_back);
    brute_force(a, b, &kCost, expected_ab, expected_ba);
    check_same(ab, expected_ab);
    for (int j = 0; j < 160; ++j) CHECK(bb_back.index[size_t(j)] == j % 40);
  }
}

TEST_CASE("nearest match: non-finite or mismatched input is an error") {
  std::mt19937 rng(4);
  Points a = random_points(10, 3, rng);
  const Points b = random_points(12, 3, rng);
  Matches ab;
  NearestMatcher matcher;
  a.attributes(3, 1) = std::nan("");
  CHECK_THROWS_AS(matcher.match_weighted(a.positions, a.attributes, b.positions, b.attributes,
                                         kCost, &ab, nullptr),
                  Error);
  a = random_points(10, 4, rng);
  CHECK_THROWS_AS(matcher.match_weighted(a.positions, a.attributes, b.positions, b.attributes,
                                         kCost, &ab, nullptr),
                  Error);
  CHECK_THROWS_AS(matcher.match_squared(Eigen::MatrixX2d(0, 2), b.positions, &ab, nullptr), Error);
}
