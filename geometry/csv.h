#pragma once
// CSV files as the dataset manifests use them (RFC 4180: fields with a comma, quote or newline
// are quoted, quotes doubled). The first row is the header.
#include <map>
#include <string>
#include <vector>

namespace meshinv {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // each as long as the header

  // Index of column `name`; throws meshinv::Error naming `file` if there is none.
  size_t column(const std::string& name, const std::string& file) const;
};

// Every record of the file, the header first, each with as many fields as it has (for lists
// where a row of the wrong length fails alone). Throws meshinv::Error naming `path` if it is
// missing, empty or has an unterminated quote. Blank lines are skipped.
std::vector<std::vector<std::string>> read_csv_records(const std::string& path);

// Throws meshinv::Error naming `path` if it is missing, has no header, an unterminated quote or a
// row whose field count differs from the header's. Blank lines are skipped.
CsvTable read_csv(const std::string& path);

// `field` quoted if it needs to be.
std::string csv_field(const std::string& field);

// The fields joined by commas, each through csv_field, with a trailing newline.
std::string csv_line(const std::vector<std::string>& fields);

}  // namespace meshinv
