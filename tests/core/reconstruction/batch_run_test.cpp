#include "core/reconstruction/batch_run.h"

#include <doctest/doctest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/core/reconstruction/job_inputs.h"

using namespace meshinv;
using namespace meshinv::reconstruction;
namespace fs = std::filesystem;

TEST_CASE("a batch runs its shard's items, keeps finished ones, and goes on after failures") {
  const test::ScratchFolder folder;
  const test::JobInputs inputs = test::write_job_inputs(folder, 0);
  const std::string list = folder.file("list.csv");
  {
    std::ofstream csv(list);
    csv << "photo,mask,class,camera\n"
        << inputs.photo << "," << inputs.mask << ",,\n"                // item 0: good
        << folder.file("missing.png") << "," << inputs.mask << ",,\n"  // item 1: no such photo
        << ",,,\n"                                                     // item 2: a bad row
        << inputs.photo << "," << inputs.mask << ",,\n";               // item 3: good
  }
  const std::vector<BatchRow> rows = read_batch_list(list, folder.file("out"));
  REQUIRE(rows.size() == 4);
  ReconstructionMethod method(inputs.model, test::tiny_options());
  std::vector<size_t> finished;
  std::vector<std::string> failures;
  const BatchEvents events{
      [&](size_t item, const BatchRow& row, const JobOutcome& outcome) {
        finished.push_back(item);
        CHECK(outcome.written.report_path == (row.output / "report.json").string());
      },
      [&](const std::string& what, const std::string& reason) {
        failures.push_back(what + ": " + reason);
      }};

  const BatchCounts first = run_batch(method, list, rows, {}, scaleout::Shard{0, 1}, {}, events);
  CHECK(first.done == 2);
  CHECK(first.skipped == 0);
  CHECK(first.failed == 2);
  CHECK(finished == std::vector<size_t>{0, 3});
  REQUIRE(failures.size() == 2);
  CHECK(failures[0].find("item 1 (" + folder.file("missing.png") + ")") == 0);
  CHECK(failures[0].find("missing.png") != std::string::npos);
  CHECK(failures[1].find("item 2 (" + list + " row 3)") == 0);
  CHECK(fs::exists(rows[0].output / "report.json"));
  CHECK(fs::exists(rows[3].output / "report.json"));
  CHECK_FALSE(fs::exists(rows[1].output));

  // A rerun keeps the finished items; shard 1/2 sees items 1 and 3 only.
  finished.clear();
  failures.clear();
  const BatchCounts rerun = run_batch(method, list, rows, {}, scaleout::Shard{1, 2}, {}, events);
  CHECK(rerun.done == 0);
  CHECK(rerun.skipped == 1);
  CHECK(rerun.failed == 1);
  CHECK(finished.empty());
}

TEST_CASE("a cancelled batch stops before its next item") {
  const test::ScratchFolder folder;
  const test::JobInputs inputs = test::write_job_inputs(folder, 0);
  const std::string list = folder.file("list.csv");
  std::ofstream(list) << "photo,mask\n" << inputs.photo << "," << inputs.mask << "\n";
  const std::vector<BatchRow> rows = read_batch_list(list, folder.file("out"));
  ReconstructionMethod method(inputs.model, test::tiny_options());
  std::atomic<bool> requested{true};
  JobControl control;
  control.cancellation = Cancellation(requested);
  const BatchEvents events{[](size_t, const BatchRow&, const JobOutcome&) {},
                           [](const std::string&, const std::string&) {}};
  CHECK_THROWS_AS(run_batch(method, list, rows, {}, scaleout::Shard{0, 1}, control, events), Cancelled);
  CHECK_FALSE(fs::exists(rows[0].output));
}
