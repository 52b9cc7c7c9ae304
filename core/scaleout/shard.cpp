#include "core/scaleout/shard.h"

#include <cerrno>
#include <cstdlib>

#include "geometry/error.h"

namespace meshinv::scaleout {
namespace {

// A whole decimal number, or none ("", "3x", "-" and overflows are none).
std::optional<long> whole_number(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (errno != 0 || *end != '\0' || value < -(1L << 30) || value > (1L << 30)) return std::nullopt;
  return value;
}

// The Slurm variable `name` as a number; `fallback` when unset (none: required).
long slurm_number(const EnvironmentLookup& environment, const std::string& name,
                  std::optional<long> fallback) {
  const std::optional<std::string> text = environment(name);
  if (!text) {
    if (fallback) return *fallback;
    throw Error("--shard slurm: " + name +
                " is not set: run the command as a task of an `sbatch --array` job "
                "(scripts/slurm/), or give --shard i/N");
  }
  const std::optional<long> value = whole_number(*text);
  if (!value) throw Error("--shard slurm: " + name + "='" + *text + "' is not a whole number");
  return *value;
}

}  // namespace

std::string Shard::name() const { return std::to_string(index) + "/" + std::to_string(count); }

std::string Shard::record_name() const {
  return std::to_string(index) + "-of-" + std::to_string(count);
}

std::vector<Shard> missing_shards(int count, const std::vector<int>& present) {
  std::vector<bool> reported(size_t(count), false);
  for (int index : present) {
    if (index >= 0 && index < count) reported[size_t(index)] = true;
  }
  std::vector<Shard> missing;
  for (int i = 0; i < count; ++i) {
    if (!reported[size_t(i)]) missing.push_back({i, count});
  }
  return missing;
}

std::string shard_names(const std::vector<Shard>& shards, size_t at_most) {
  std::string names;
  for (size_t k = 0; k < shards.size() && k < at_most; ++k) {
    names += (names.empty() ? "" : ", ") + shards[k].name();
  }
  if (shards.size() > at_most) names += " and " + std::to_string(shards.size() - at_most) + " more";
  return names;
}

std::optional<std::string> environment_variable(const std::string& name) {
  const char* value = std::getenv(name.c_str());
  if (!value || !*value) return std::nullopt;
  return std::string(value);
}

Shard slurm_array_shard(const EnvironmentLookup& environment) {
  const long id = slurm_number(environment, "SLURM_ARRAY_TASK_ID", std::nullopt);
  const long min = slurm_number(environment, "SLURM_ARRAY_TASK_MIN", 0L);
  const long step = slurm_number(environment, "SLURM_ARRAY_TASK_STEP", 1L);
  if (step < 1) throw Error("--shard slurm: SLURM_ARRAY_TASK_STEP=" + std::to_string(step));
  const bool has_count = environment("SLURM_ARRAY_TASK_COUNT").has_value();
  const bool has_max = environment("SLURM_ARRAY_TASK_MAX").has_value();
  const long count =
      has_count
          ? slurm_number(environment, "SLURM_ARRAY_TASK_COUNT", std::nullopt)
          : (slurm_number(environment, "SLURM_ARRAY_TASK_MAX", std::nullopt) - min) / step + 1;
  // A list such as --array=1,4,7 has a count but no range from MIN to MAX.
  const bool range =
      !has_count || !has_max ||
      (slurm_number(environment, "SLURM_ARRAY_TASK_MAX", std::nullopt) - min) / step + 1 == count;
  const long offset = id - min;
  if (!range || count < 1 || offset < 0 || offset % step != 0 || offset / step >= count) {
    throw Error("--shard slurm: task " + std::to_string(id) + " of an array of " +
                std::to_string(count) + " from " + std::to_string(min) + " in steps of " +
                std::to_string(step) +
                " is not in one contiguous range: submit with --array=A-B or --array=A-B:S");
  }
  return {int(offset / step), int(count)};
}

Shard parse_shard(const std::string& text, const EnvironmentLookup& environment) {
  if (text == "slurm") return slurm_array_shard(environment);
  const size_t slash = text.find('/');
  if (slash != std::string::npos) {
    const std::optional<long> i = whole_number(text.substr(0, slash));
    const std::optional<long> n = whole_number(text.substr(slash + 1));
    if (i && n && *n >= 1 && *i >= 0 && *i < *n) return {int(*i), int(*n)};
  }
  throw Error("option --shard expects i/N with 0 <= i < N, or slurm, got '" + text + "'");
}

}  // namespace meshinv::scaleout
