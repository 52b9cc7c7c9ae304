#pragma once
// An option's comma-separated list of positive numbers (evaluate --thresholds, evaluate
// sensitivity --etas).
#include <string>
#include <vector>

namespace meshinv::cli {

// Throws meshinv::Error naming --`option` unless `text` is one or more finite positive numbers
// separated by commas.
std::vector<double> parse_positive_numbers(const std::string& option, const std::string& text);

}  // namespace meshinv::cli
