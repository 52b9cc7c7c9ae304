#include "tools/number_list.h"

#include <cmath>
#include <sstream>

#include "geometry/error.h"

namespace meshinv::cli {

std::vector<double> parse_positive_numbers(const std::string& option, const std::string& text) {
  std::vector<double> values;
  std::stringstream cells(text);
  for (std::string cell; std::getline(cells, cell, ',');) {
    size_t used = 0;
    double v = 0;
    try {
      v = std::stod(cell, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != cell.size() || !std::isfinite(v) || v <= 0) {
      throw Error("option --" + option + " expects positive numbers separated by commas, got '" +
                  text + "'");
    }
    values.push_back(v);
  }
  if (values.empty()) throw Error("option --" + option + " is empty");
  return values;
}

}  // namespace meshinv::cli
