#include "core/reconstruction/job_progress.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/core/reconstruction/job_inputs.h"

using namespace meshinv;
using namespace meshinv::reconstruction;

TEST_CASE("a job's percentages rise from the start to 100 through the inversion's phases") {
  const test::ScratchFolder folder;
  const test::JobInputs inputs = test::write_job_inputs(folder, 0);
  const inversion::InversionOptions options = test::tiny_options();
  ReconstructionMethod method(inputs.model, options);
  std::vector<int> percents;
  std::vector<std::string> whats;
  const JobPercentMeter::Report host = [&](int percent, const std::string& what) {
    percents.push_back(percent);
    whats.push_back(what);
    return true;
  };
  JobPercentMeter meter(host, options, false, 3, 95);
  const ReconstructionJob job = test::job_for(inputs, folder.file("out"));
  run_reconstruction_job(method, job, {}, {std::ref(meter), meter.cancellation()});
  meter.report(100, "done");
  REQUIRE(percents.size() >= 3);
  for (size_t i = 1; i < percents.size(); ++i) CHECK(percents[i] >= percents[i - 1]);
  CHECK(percents.front() >= 3);
  const auto writing =
      std::find(whats.begin(), whats.end(), "writing the mesh, texture and report");
  REQUIRE(writing != whats.end());
  CHECK(percents[size_t(writing - whats.begin())] == 95);
  CHECK(percents.back() == 100);
}

TEST_CASE("a host's stop answer cancels the job and leaves no output") {
  const test::ScratchFolder folder;
  const test::JobInputs inputs = test::write_job_inputs(folder, 0);
  const inversion::InversionOptions options = test::tiny_options();
  ReconstructionMethod method(inputs.model, options);
  int reports = 0;
  const JobPercentMeter::Report host = [&](int, const std::string&) { return ++reports < 2; };
  JobPercentMeter meter(host, options, false, 3, 95);
  const ReconstructionJob job = test::job_for(inputs, folder.file("out"));
  CHECK_THROWS_AS(run_reconstruction_job(method, job, {}, {std::ref(meter), meter.cancellation()}),
                  Cancelled);
  CHECK_FALSE(std::filesystem::exists(folder.file("out")));
}
