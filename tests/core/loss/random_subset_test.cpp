#include "core/loss/random_subset.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <set>

using namespace meshinv::loss;

TEST_CASE("random subset: distinct in-range indices and reproducible from the seed") {
  RandomSubset a(42), b(42), c(43);
  const std::vector<int> first = a.draw(20000, 8192);
  REQUIRE(first.size() == 8192);
  CHECK(std::set<int>(first.begin(), first.end()).size() == 8192);
  CHECK(*std::min_element(first.begin(), first.end()) >= 0);
  CHECK(*std::max_element(first.begin(), first.end()) < 20000);
  CHECK(b.draw(20000, 8192) == first);
  CHECK(c.draw(20000, 8192) != first);
  CHECK(a.draw(20000, 8192) != first);  // a fresh subset on every call, as the reference draws
}

TEST_CASE("random subset: all points in order when they fit") {
  RandomSubset subset(1);
  const std::vector<int> all = subset.draw(300, 8192);
  REQUIRE(all.size() == 300);
  for (int i = 0; i < 300; ++i) CHECK(all[size_t(i)] == i);
  CHECK(subset.draw(0, 10).empty());
}

TEST_CASE("random subset: every index is about equally likely") {
  RandomSubset subset(7);
  std::vector<int> hits(100, 0);
  for (int draw = 0; draw < 2000; ++draw) {
    for (const int i : subset.draw(100, 10)) ++hits[size_t(i)];
  }
  // 200 expected per index; ±30 % is > 4 standard deviations.
  for (const int h : hits) {
    CHECK(h > 140);
    CHECK(h < 260);
  }
}
