#pragma once
// CSV files with a header row (RFC 4180 quoting: fields with commas, quotes or line breaks are
// quoted, quotes doubled): the dataset and pseudo-GT manifests.
#include <map>
#include <string>
#include <vector>

namespace meshinv::cli {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // each as long as the header
  std::vector<int> line_numbers;               // per row: its line in the file (for messages)

  // Column index of `name`, or −1.
  int column(const std::string& name) const;
};

// Throws meshinv::Error naming `path` if it is missing, empty, has an unterminated quote, or a row
// with more fields than the header (shorter rows are padded with empty fields).
CsvTable read_csv(const std::string& path);

// One CSV line (no line break) of `fields`, quoting where needed.
std::string csv_line(const std::vector<std::string>& fields);

}  // namespace meshinv::cli
