// The dataset's reproducibility contract: item_rng's streams are pinned to the values of the
// generator before it moved into core (6991ad0's tools/dataset_command.cpp), so that a dataset
// stays reproducible from its seed.
#include "core/dataset/item_seed.h"

#include <doctest/doctest.h>

#include <vector>

using namespace meshinv::dataset;

namespace {

std::vector<uint32_t> first_draws(uint32_t seed, const std::string& asset, int view) {
  std::mt19937 rng = item_rng(seed, asset, view);
  const uint32_t a = uint32_t(rng()), b = uint32_t(rng()), c = uint32_t(rng());
  return {a, b, c};
}

}  // namespace

TEST_CASE("item seed: the asset hash is 32-bit FNV-1a") {
  CHECK(asset_id_hash("") == 2166136261u);  // the offset basis
  CHECK(asset_id_hash("trigger-cordo_kitcar") == 3740571610u);
}

TEST_CASE("item seed: item_rng's first draws are pinned") {
  CHECK(first_draws(0, "trigger-cordo_kitcar", 0) ==
        std::vector<uint32_t>{4190591894u, 446780260u, 2528245295u});
  CHECK(first_draws(0, "trigger-cordo_kitcar", 1) ==
        std::vector<uint32_t>{3181199014u, 3306284033u, 1197972723u});
  CHECK(first_draws(7, "a", 3) == std::vector<uint32_t>{1666973184u, 3725171942u, 1835560751u});
}
