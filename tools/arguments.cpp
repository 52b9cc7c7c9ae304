#include "tools/arguments.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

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
    if (name == "h") name = "help";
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

namespace {

// `text` read whole as a decimal integer, or nothing.
std::optional<int> whole_int(const std::string& text) {
  size_t used = 0;
  try {
    const int value = std::stoi(text, &used);
    if (used > 0 && used == text.size()) return value;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

// `text` read whole as a finite number, or nothing.
std::optional<double> whole_number(const std::string& text) {
  size_t used = 0;
  try {
    const double value = std::stod(text, &used);
    if (used > 0 && used == text.size() && std::isfinite(value)) return value;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

}  // namespace

int Arguments::get_int(const std::string& name, int fallback) const {
  const auto value = get(name);
  if (!value) return fallback;
  const auto parsed = whole_int(*value);
  if (!parsed) throw Error("option --" + name + " expects an integer, got '" + *value + "'");
  return *parsed;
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
  const auto parsed = whole_number(*value);
  if (!parsed) throw Error("option --" + name + " expects a number, got '" + *value + "'");
  return parsed;
}

double Arguments::get_number(const std::string& name, double fallback, double minimum,
                             double maximum) const {
  const double value = get_number(name).value_or(fallback);
  if (has(name) && !(value >= minimum && value <= maximum)) {
    std::ostringstream range;
    range << "[" << minimum << ", " << maximum << "]";
    throw Error("option --" + name + " must be in " + range.str() + ", got " + *get(name));
  }
  return value;
}

std::optional<std::vector<double>> Arguments::get_positive_numbers(const std::string& name) const {
  const auto text = get(name);
  if (!text) return std::nullopt;
  std::vector<double> values;
  std::stringstream cells(*text);
  for (std::string cell; std::getline(cells, cell, ',');) {
    const auto v = whole_number(cell);
    if (!v || *v <= 0) {
      throw Error("option --" + name + " expects positive numbers separated by commas, got '" +
                  *text + "'");
    }
    values.push_back(*v);
  }
  if (values.empty()) throw Error("option --" + name + " is empty");
  return values;
}

scaleout::Shard Arguments::get_shard() const {
  const auto text = get("shard");
  if (!text) return {};
  return scaleout::parse_shard(*text, scaleout::environment_variable);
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

bool printed_help(const Arguments& args, const std::string& usage,
                  const std::vector<OptionSpec>& options) {
  if (!args.has("help")) return false;
  std::cout << usage << usage_lines(options);
  return true;
}

}  // namespace meshinv::cli
