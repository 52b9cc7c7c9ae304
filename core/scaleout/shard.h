#pragma once
// Which share of a batch one process runs (issue 21): items k with k mod count = index. Given as
// `--shard i/N`, or `--shard slurm` for a task of an `sbatch --array` job, whose index and count
// come from Slurm's environment (SLURM_ARRAY_TASK_ID, _COUNT, _MIN, _MAX, _STEP), so one sbatch
// script serves any array size.
#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace meshinv::scaleout {

struct Shard {
  int index = 0, count = 1;

  bool whole() const { return count == 1; }
  bool owns(size_t item) const { return item % size_t(count) == size_t(index); }
  std::string name() const;  // "i/N"
  // "i-of-N": the name of this shard's record in a sharded run's shards/ folder (evaluate,
  // reconstruct --batch and pseudogt each write theirs there, a file or a folder).
  std::string record_name() const;
};

// The shards of `count` that are not among `present` (their indices), in index order: what a
// join of a sharded run reports missing.
std::vector<Shard> missing_shards(int count, const std::vector<int>& present);

// "0/4, 2/4" for a message; past `at_most` names, " and K more".
std::string shard_names(const std::vector<Shard>& shards,
                        size_t at_most = std::numeric_limits<size_t>::max());

// A variable of the process's environment, or none when unset or empty.
std::optional<std::string> environment_variable(const std::string& name);
using EnvironmentLookup = std::function<std::optional<std::string>(const std::string&)>;

// "i/N" with 0 <= i < N, or "slurm" (slurm_array_shard). Throws meshinv::Error naming the option.
Shard parse_shard(const std::string& text, const EnvironmentLookup& environment);

// The shard of this Slurm array task. Index (ID − MIN) / STEP, count _COUNT (else
// (MAX − MIN) / STEP + 1); MIN 0 and STEP 1 when unset. Throws meshinv::Error when the task
// variables are absent (not run by `sbatch --array`) or describe no contiguous range
// (`--array=0-9:2` is one, `--array=1,4,7` is not).
Shard slurm_array_shard(const EnvironmentLookup& environment);

}  // namespace meshinv::scaleout
