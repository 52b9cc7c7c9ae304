#include "core/scaleout/shard.h"

#include <doctest/doctest.h>

#include <map>
#include <vector>

#include "geometry/error.h"

using meshinv::scaleout::parse_shard;
using meshinv::scaleout::Shard;

namespace {

// The environment of a Slurm array task, as sbatch sets it.
meshinv::scaleout::EnvironmentLookup environment(std::map<std::string, std::string> variables) {
  return [variables](const std::string& name) -> std::optional<std::string> {
    const auto found = variables.find(name);
    if (found == variables.end()) return std::nullopt;
    return found->second;
  };
}

std::string error_of(const std::string& text, const meshinv::scaleout::EnvironmentLookup& env) {
  try {
    parse_shard(text, env);
  } catch (const meshinv::Error& error) {
    return error.what();
  }
  return "";
}

}  // namespace

TEST_CASE("--shard i/N gives the share of items k with k mod N = i") {
  const auto none = environment({});
  const Shard shard = parse_shard("2/5", none);
  CHECK(shard.index == 2);
  CHECK(shard.count == 5);
  CHECK(shard.name() == "2/5");
  CHECK(shard.owns(7));
  CHECK_FALSE(shard.owns(8));
  CHECK(parse_shard("0/1", none).whole());
  for (const char* bad : {"5/5", "-1/3", "1/0", "1/", "/3", "a/b", "3", "1/2x", "slurmy"}) {
    CHECK_MESSAGE(error_of(bad, none).find("expects i/N") != std::string::npos, bad);
  }
}

TEST_CASE("--shard slurm reads the array task's index and count from Slurm's environment") {
  // sbatch --array=0-3
  Shard shard = parse_shard("slurm", environment({{"SLURM_ARRAY_TASK_ID", "2"},
                                                  {"SLURM_ARRAY_TASK_COUNT", "4"},
                                                  {"SLURM_ARRAY_TASK_MIN", "0"},
                                                  {"SLURM_ARRAY_TASK_MAX", "3"},
                                                  {"SLURM_ARRAY_TASK_STEP", "1"}}));
  CHECK(shard.name() == "2/4");
  // sbatch --array=10-18:4 (tasks 10, 14, 18), without the count: from min, max and step.
  shard = parse_shard("slurm", environment({{"SLURM_ARRAY_TASK_ID", "14"},
                                            {"SLURM_ARRAY_TASK_MIN", "10"},
                                            {"SLURM_ARRAY_TASK_MAX", "18"},
                                            {"SLURM_ARRAY_TASK_STEP", "4"}}));
  CHECK(shard.name() == "1/3");
}

TEST_CASE("--shard slurm outside an array task, or in an array with gaps, is refused") {
  CHECK(error_of("slurm", environment({})).find("SLURM_ARRAY_TASK_ID is not set") !=
        std::string::npos);
  CHECK(error_of("slurm", environment({{"SLURM_ARRAY_TASK_ID", "1"}}))
            .find("SLURM_ARRAY_TASK_MAX is not set") != std::string::npos);
  CHECK(error_of("slurm",
                 environment({{"SLURM_ARRAY_TASK_ID", "x"}, {"SLURM_ARRAY_TASK_COUNT", "2"}}))
            .find("not a whole number") != std::string::npos);
  // sbatch --array=1,4,7: three tasks, no range from 1 to 7 in steps of 1.
  for (const char* id : {"1", "4", "7"}) {
    const std::string error = error_of("slurm", environment({{"SLURM_ARRAY_TASK_ID", id},
                                                             {"SLURM_ARRAY_TASK_COUNT", "3"},
                                                             {"SLURM_ARRAY_TASK_MIN", "1"},
                                                             {"SLURM_ARRAY_TASK_MAX", "7"},
                                                             {"SLURM_ARRAY_TASK_STEP", "1"}}));
    CHECK_MESSAGE(error.find("not in one contiguous range") != std::string::npos, id);
  }
}

TEST_CASE("a join's missing shards are those of the count without a record, named in order") {
  const std::vector<Shard> missing = meshinv::scaleout::missing_shards(5, {3, 0, 2});
  REQUIRE(missing.size() == 2);
  CHECK(missing[0].name() == "1/5");
  CHECK(missing[1].name() == "4/5");
  CHECK(meshinv::scaleout::missing_shards(2, {1, 0}).empty());
  CHECK(meshinv::scaleout::shard_names(missing) == "1/5, 4/5");
  CHECK(meshinv::scaleout::shard_names(meshinv::scaleout::missing_shards(30, {}), 2) ==
        "0/30, 1/30 and 28 more");
}
