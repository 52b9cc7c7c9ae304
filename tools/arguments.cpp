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
