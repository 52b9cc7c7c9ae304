// The asset-to-shard assignment of a sharded pseudo-GT build (core/pseudogt/asset_shards.h), on a
// dataset manifest read as the build reads it: assets numbered by first appearance, every row of
// an asset in one shard, each row in exactly one shard of N, manifest order kept within a shard,
// and a shard with no asset (N beyond the assets) empty.
#include "core/pseudogt/asset_shards.h"

#include <doctest/doctest.h>

#include <fstream>
#include <map>
#include <set>

#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::pseudogt;

namespace {

// Six train rows of four assets, interleaved, and a val row of a fifth that the split leaves out
// (it must not take an asset number).
std::vector<PseudoGtInput> interleaved_inputs(const test::ScratchFolder& folder) {
  const std::string manifest = folder.file("manifest.csv");
  std::ofstream(manifest) << "id,split,asset,class,photo,mask,camera,gt_mesh,status,reason\n"
                             "b1,train,bus,0,b1.png,b1_m.png,b1.json,,ok,\n"
                             "x1,val,van,0,x1.png,x1_m.png,x1.json,,ok,\n"
                             "a1,train,auto,0,a1.png,a1_m.png,a1.json,,ok,\n"
                             "b2,train,bus,0,b2.png,b2_m.png,b2.json,,ok,\n"
                             "c1,train,cab,1,c1.png,c1_m.png,c1.json,,skipped,no photo\n"
                             "d1,train,deux,1,d1.png,d1_m.png,d1.json,,ok,\n"
                             "a2,train,auto,0,a2.png,a2_m.png,a2.json,,ok,\n";
  return read_pseudogt_inputs(manifest, dataset::Split::train);
}

std::vector<std::string> ids(const std::vector<PseudoGtInput>& inputs) {
  std::vector<std::string> out;
  for (const PseudoGtInput& input : inputs) out.push_back(input.id);
  return out;
}

}  // namespace

TEST_CASE("asset shards: assets by first appearance, a mod N = i, manifest order kept") {
  const test::ScratchFolder folder;
  const std::vector<PseudoGtInput> inputs = interleaved_inputs(folder);
  REQUIRE(ids(inputs) == std::vector<std::string>{"b1", "a1", "b2", "c1", "d1", "a2"});
  CHECK(asset_numbers(inputs) == std::vector<size_t>{0, 1, 0, 2, 3, 1});
  // bus 0 and cab 2 in shard 0, auto 1 and deux 3 in shard 1; the dataset's skipped row goes
  // with its asset (its shard's record carries its reason).
  CHECK(ids(shard_inputs(inputs, {0, 2})) == std::vector<std::string>{"b1", "b2", "c1"});
  CHECK(ids(shard_inputs(inputs, {1, 2})) == std::vector<std::string>{"a1", "d1", "a2"});
  CHECK(ids(shard_inputs(inputs, {0, 1})) == ids(inputs));
}

TEST_CASE("asset shards: every row in exactly one shard, an asset never split, empty shards") {
  const test::ScratchFolder folder;
  const std::vector<PseudoGtInput> inputs = interleaved_inputs(folder);
  for (int count = 1; count <= 7; ++count) {
    std::map<std::string, int> shard_of_row;
    std::map<std::string, std::set<int>> shards_of_asset;
    for (int index = 0; index < count; ++index) {
      const std::vector<PseudoGtInput> owned = shard_inputs(inputs, {index, count});
      // Four assets: shards 4, 5 and 6 of 7 run nothing.
      if (index >= 4) CHECK(owned.empty());
      for (const PseudoGtInput& input : owned) {
        CHECK(shard_of_row.emplace(input.id, index).second);
        shards_of_asset[input.asset].insert(index);
      }
    }
    CHECK(shard_of_row.size() == inputs.size());
    for (const auto& [asset, shards] : shards_of_asset) CHECK_MESSAGE(shards.size() == 1, asset);
  }
}
