#pragma once
// Command-line options of one subcommand: `--name value` pairs, `--flag`s and positionals, and
// the typed readings of their values. Unknown options are an error that lists the valid ones;
// every reading's error names its option.
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/scaleout/shard.h"
#include "geometry/error.h"

namespace meshinv::cli {

struct OptionSpec {
  std::string name;  // without the leading "--"
  bool takes_value;
  std::string help;
};

class Arguments {
 public:
  // Parses argv[first..argc) against `options`; throws meshinv::Error for an unknown option or a
  // missing value.
  Arguments(int argc, char** argv, int first, const std::vector<OptionSpec>& options);

  bool has(const std::string& name) const { return values_.count(name) > 0; }
  std::optional<std::string> get(const std::string& name) const;
  std::string require(const std::string& name) const;
  int get_int(const std::string& name, int fallback) const;
  // The same, and throws meshinv::Error naming the option unless the value is in
  // [minimum, maximum].
  int get_int(const std::string& name, int fallback, int minimum,
              int maximum = std::numeric_limits<int>::max()) const;
  // A random seed: one rule for every command, a decimal integer in [0, 2^63) (JSON reports
  // and doubles keep it exactly up to 2^53; a uint64 holds every value of the range).
  uint64_t get_seed(const std::string& name, uint64_t fallback) const;
  // The option's value as a finite number, if given; throws meshinv::Error for anything else.
  std::optional<double> get_number(const std::string& name) const;
  // The same with a fallback, and an error unless the value is in [minimum, maximum].
  double get_number(const std::string& name, double fallback, double minimum, double maximum) const;
  // One or more finite positive numbers separated by commas (--thresholds, --etas).
  std::optional<std::vector<double>> get_positive_numbers(const std::string& name) const;
  // `--shard i/N` or `--shard slurm` of the batch commands (core/scaleout/shard.h); the whole
  // batch without the option.
  scaleout::Shard get_shard() const;
  // The value read by `parse` (its meshinv::Error then names the option); `fallback` without it.
  template <typename Value>
  Value get_parsed(const std::string& name, Value (*parse)(const std::string&),
                   Value fallback) const {
    if (!has(name)) return fallback;
    try {
      return parse(*get(name));
    } catch (const Error& error) {
      throw Error("option --" + name + ": " + error.what());
    }
  }
  const std::vector<std::string>& positionals() const { return positionals_; }

 private:
  std::map<std::string, std::string> values_;
  std::vector<std::string> positionals_;
};

std::string usage_lines(const std::vector<OptionSpec>& options);

// With --help: prints `usage` and the option table, and returns true (the command then ends).
bool printed_help(const Arguments& args, const std::string& usage,
                  const std::vector<OptionSpec>& options);

}  // namespace meshinv::cli
