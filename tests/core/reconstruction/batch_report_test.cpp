#include "core/reconstruction/batch_report.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/reconstruction/batch_join.h"
#include "core/reconstruction/batch_run.h"
#include "geometry/error.h"
#include "tests/core/reconstruction/job_inputs.h"

using namespace meshinv;
using namespace meshinv::reconstruction;
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

const BatchEvents kQuiet{[](size_t, const BatchRow&, const JobOutcome&) {},
                         [](const std::string&, const std::string&) {}};

// What must agree between two reports of one list: everything but timings, hosts and shards.
Json comparable(Json report) {
  report.erase("shards");
  report["summary"].erase("item_seconds");
  for (Json& item : report["items"]) item.erase("seconds");
  return report;
}

// Runs `rows` of `list` into `output` as `count` shards, each recording its run.
void run_shards(ReconstructionMethod& method, const std::string& list, const fs::path& output,
                int count) {
  const std::vector<BatchRow> rows = read_batch_list(list, output);
  for (int i = 0; i < count; ++i) {
    const scaleout::Shard shard{i, count};
    const BatchCounts counts = run_batch(method, list, rows, {}, shard, {}, kQuiet);
    const fs::path report = record_batch_run(list, rows, output, shard, counts, 1.0);
    CHECK(report.empty() == (count > 1));
    CHECK(fs::exists(shard_record_path(output, shard)));
  }
}

}  // namespace

TEST_CASE("the joined report of two shards equals the report of the unsharded run") {
  const test::ScratchFolder folder;
  const test::JobInputs inputs = test::write_job_inputs(folder, 0);
  const std::string list = folder.file("list.csv");
  std::ofstream(list) << "photo,mask\n"
                      << inputs.photo << "," << inputs.mask << "\n"  // item 0 (shard 0/2)
                      << inputs.photo << "," << inputs.mask << "\n"  // item 1 (shard 1/2)
                      << ",\n";                                      // item 2: a bad row
  ReconstructionMethod method(inputs.model, test::tiny_options());
  const fs::path sharded = folder.file("sharded"), whole = folder.file("whole");
  run_shards(method, list, sharded, 2);
  CHECK_FALSE(fs::exists(sharded / "batch_report.json"));  // the shards leave it to join
  run_shards(method, list, whole, 1);

  const JoinedBatch joined = join_batch(sharded, false);
  CHECK(joined.missing.empty());
  CHECK(joined.report_path == sharded / "batch_report.json");
  CHECK(fs::exists(sharded / "batch_report.md"));
  std::ifstream in(whole / "batch_report.json");
  const Json unsharded = Json::parse(in);
  CHECK(comparable(joined.report) == comparable(unsharded));

  const Json& items = joined.report["items"];
  REQUIRE(items.size() == 3);
  CHECK(items[0]["status"] == "done");
  CHECK(items[0]["output"] == "photo");
  CHECK(items[1]["output"] == "photo-2");
  CHECK(items[0]["mask_source"] == "given");
  CHECK(items[1]["mask_iou"].get<double>() > 0);
  CHECK(items[1]["input_view"]["pixels"].get<int>() > 0);
  CHECK(items[2]["status"] == "failed");
  CHECK(items[2]["reason"] == "the row has no photo");
  CHECK(joined.report["summary"]["done"] == 2);
  CHECK(joined.report["summary"]["failed"] == 1);
  const double mean = (items[0]["mask_iou"].get<double>() + items[1]["mask_iou"].get<double>()) / 2;
  CHECK(joined.report["summary"]["mean_mask_iou"].get<double>() == doctest::Approx(mean));
  CHECK(joined.report["shards"]["reported"] == Json({"0/2", "1/2"}));
  CHECK(unsharded["shards"]["reported"] == Json({"0/1"}));
}

TEST_CASE("join names missing shards and refuses the records of another batch") {
  const test::ScratchFolder folder;
  const std::string list = folder.file("list.csv"), other = folder.file("other.csv");
  std::ofstream(list) << "photo\n" << folder.file("a.png") << "\n" << folder.file("b.png") << "\n";
  std::ofstream(other) << "photo\n" << folder.file("c.png") << "\n";
  const fs::path output = folder.file("out");
  CHECK_THROWS_WITH_AS(join_batch(output, false), doctest::Contains("holds no shard records"),
                       Error);

  BatchCounts counts;
  counts.failed = 1;
  counts.failures.push_back({0, 1, folder.file("a.png"), "a.png: no such file"});
  const ShardRecord first = make_shard_record(list, {0, 2}, counts, 2.5);
  write_shard_record(output, first);
  const ShardRecord read = read_shard_record(shard_record_path(output, {0, 2}));
  CHECK(shard_record_json(read) == shard_record_json(first));

  CHECK_THROWS_WITH_AS(join_batch(output, false), doctest::Contains("shards 1/2 of"), Error);
  const JoinedBatch partial = join_batch(output, true);
  REQUIRE(partial.missing.size() == 1);
  CHECK(partial.missing[0].name() == "1/2");
  CHECK(partial.report["items"][0]["status"] == "failed");
  CHECK(partial.report["items"][0]["reason"] == "a.png: no such file");
  CHECK(partial.report["items"][1]["status"] == "pending");
  CHECK(partial.report["shards"]["missing"] == Json({"1/2"}));

  write_shard_record(output, make_shard_record(other, {1, 2}, {}, 1));
  const std::string files = (output / "shards" / "0-of-2.json").string() + " and " +
                            (output / "shards" / "1-of-2.json").string();
  CHECK_THROWS_WITH_AS(join_batch(output, false),
                       doctest::Contains((files + " are shards of different batches").c_str()),
                       Error);
  fs::remove(shard_record_path(output, {1, 2}));
  write_shard_record(output, make_shard_record(list, {1, 3}, {}, 1));
  CHECK_THROWS_WITH_AS(join_batch(output, true), doctest::Contains("different batches"), Error);
  fs::remove(shard_record_path(output, {1, 3}));

  // A list edited after its shards ran: its items may have moved.
  write_shard_record(output, make_shard_record(list, {1, 2}, {}, 1));
  std::ofstream(list, std::ios::app) << folder.file("d.png") << "\n";
  CHECK_THROWS_WITH_AS(join_batch(output, false), doctest::Contains("changed since"), Error);
}
