#include "tools/csv_table.h"

#include <fstream>
#include <sstream>

#include "geometry/error.h"

namespace meshinv::cli {

int CsvTable::column(const std::string& name) const {
  for (size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return int(i);
  }
  return -1;
}

CsvTable read_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw file_error(path, "cannot read the CSV file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();

  std::vector<std::vector<std::string>> records;
  std::vector<int> lines;
  std::vector<std::string> record;
  std::string field;
  bool quoted = false, any = false;
  int line = 1, record_line = 1;
  auto end_record = [&]() {
    record.push_back(field);
    field.clear();
    // A blank line is no record.
    if (record.size() > 1 || !record[0].empty() || any) {
      records.push_back(record);
      lines.push_back(record_line);
    }
    record.clear();
    any = false;
  };
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        if (c == '\n') ++line;
        field += c;
      }
    } else if (c == '"') {
      quoted = any = true;
    } else if (c == ',') {
      record.push_back(field);
      field.clear();
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      end_record();
      record_line = ++line;
    } else {
      field += c;
    }
  }
  if (quoted)
    throw file_error(path, "line " + std::to_string(record_line) + ": unterminated quote");
  if (!field.empty() || !record.empty() || any) end_record();
  if (records.empty()) throw file_error(path, "is empty (no header row)");

  CsvTable table;
  table.header = records[0];
  for (size_t r = 1; r < records.size(); ++r) {
    if (records[r].size() > table.header.size()) {
      throw file_error(path, "line " + std::to_string(lines[r]) + " has " +
                                 std::to_string(records[r].size()) + " fields, the header " +
                                 std::to_string(table.header.size()));
    }
    records[r].resize(table.header.size());
    table.rows.push_back(records[r]);
    table.line_numbers.push_back(lines[r]);
  }
  return table;
}

std::string csv_line(const std::vector<std::string>& fields) {
  std::string line;
  for (size_t i = 0; i < fields.size(); ++i) {
    if (i) line += ',';
    const std::string& f = fields[i];
    if (f.find_first_of(",\"\n\r") == std::string::npos) {
      line += f;
      continue;
    }
    line += '"';
    for (const char c : f) {
      if (c == '"') line += '"';
      line += c;
    }
    line += '"';
  }
  return line;
}

}  // namespace meshinv::cli
