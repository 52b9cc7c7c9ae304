#include "tools/arguments.h"

#include <algorithm>
#include <cmath>

#include "geometry/error.h"

namespace meshinv::cli {

Arguments::Arguments(int argc, char** argv, int first, const std::vector<OptionSpec>& options) {
  for (int i = first; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--", 0) != 0 && !(arg.size() == 2 && arg[0] == '-' && arg[1] != '-')) {
      positionals_.push_back(arg);
      continue;
    }
    std::string name = arg.substr(arg[1] == '-' ? 2 : 1);
    if (name == "o") name = "output";
    const OptionSpec* spec = nullptr;
    for (const OptionSpec& o : options) {
      if (o.name == name) spec = &o;
    }
    if (!spec) throw Error("unknown option " + arg + "; valid options:\n" + usage_lines(options));
    if (spec->takes_value) {
      if (i + 1 >= argc) throw Error("option --" + name + " needs a value");
      values_[name] = argv[++i];
    } else {
      values_[name] = "";
    }
  }
}

std::optional<std::string> Arguments::get(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string Arguments::require(const std::string& name) const {
  const auto value = get(name);
  if (!value) throw Error("missing required option --" + name);
  return *value;
}

int Arguments::get_int(const std::string& name, int fallback) const {
  const auto value = get(name);
  if (!value) return fallback;
  size_t used = 0;
  int parsed = 0;
  try {
    parsed = std::stoi(*value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != value->size()) {
    throw Error("option --" + name + " expects an integer, got '" + *value + "'");
  }
  return parsed;
}

int Arguments::get_int(const std::string& name, int fallback, int minimum, int maximum) const {
  const int value = get_int(name, fallback);
  if (has(name) && (value < minimum || value > maximum)) {
    throw Error("option --" + name + " must be in [" + std::to_string(minimum) + ", " +
                std::to_string(maximum) + "], got " + std::to_string(value));
  }
  return value;
}

uint64_t Arguments::get_seed(const std::string& name, uint64_t fallback) const {
  const auto value = get(name);
  if (!value) return fallback;
  const Error invalid("option --" + name + " expects an integer in [0, 2^63), got '" + *value +
                      "'");
  // Digits only: stoull would accept a sign, and wrap "-3" around to 2^64 − 3.
  if (value->empty() || value->size() > 19 ||
      value->find_first_not_of("0123456789") != std::string::npos) {
    throw invalid;
  }
  const uint64_t seed = std::stoull(*value);
  if (seed >= (uint64_t(1) << 63)) throw invalid;
  return seed;
}

std::optional<double> Arguments::get_number(const std::string& name) const {
  const auto value = get(name);
  if (!value) return std::nullopt;
  size_t used = 0;
  double parsed = 0;
  try {
    parsed = std::stod(*value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != value->size() || !std::isfinite(parsed)) {
    throw Error("option --" + name + " expects a number, got '" + *value + "'");
  }
  return parsed;
}

std::string usage_lines(const std::vector<OptionSpec>& options) {
  std::string text;
  for (const OptionSpec& o : options) {
    std::string left = "  --" + o.name + (o.takes_value ? " VALUE" : "");
    left.resize(std::max<size_t>(left.size() + 2, 26), ' ');
    text += left + o.help + "\n";
  }
  return text;
}

}  // namespace meshinv::cli
