#include "core/reconstruction/batch_list.h"

#include <set>

#include "geometry/csv.h"

namespace meshinv::reconstruction {
namespace {

namespace fs = std::filesystem;

constexpr size_t kColumns = 4;  // photo, mask, class, camera

std::optional<std::int64_t> parse_class(const std::string& field, std::string& error) {
  if (field.empty()) return std::nullopt;
  size_t used = 0;
  std::int64_t value = 0;
  try {
    value = std::stoll(field, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != field.size()) {
    error = "class '" + field + "' is not an integer";
    return std::nullopt;
  }
  return value;
}

// The row's fields (a good row's), paths resolved against `folder`.
void read_fields(const std::vector<std::string>& fields, const fs::path& folder, BatchRow& row) {
  const auto resolve = [&](const std::string& path) {
    return fs::path(path).is_absolute() || folder.empty() ? path : (folder / path).string();
  };
  const auto optional_path = [&](size_t column) -> std::optional<std::string> {
    if (column >= fields.size() || fields[column].empty()) return std::nullopt;
    return resolve(fields[column]);
  };
  row.photo = resolve(fields[0]);
  row.mask = optional_path(1);
  row.class_index = parse_class(fields.size() > 2 ? fields[2] : std::string(), row.error);
  row.camera = optional_path(3);
}

// `stem`, or `stem-<row>` (then `-2`, `-3`, …) when an earlier row took it, skipping names taken
// and every row's plain stem (so that `car-3` never takes the folder of a photo car-3.png).
std::string item_name(const std::string& stem, int row, const std::set<std::string>& stems,
                      std::set<std::string>& taken) {
  std::string name = stem;
  if (taken.count(name)) {
    const std::string base = stem + "-" + std::to_string(row);
    name = base;
    for (int k = 2; taken.count(name) || stems.count(name); ++k) {
      name = base + "-" + std::to_string(k);
    }
  }
  taken.insert(name);
  return name;
}

}  // namespace

std::vector<BatchRow> read_batch_list(const std::string& list, const fs::path& output) {
  const std::vector<std::vector<std::string>> records = read_csv_records(list);
  const fs::path folder = fs::path(list).parent_path();
  std::set<std::string> stems, taken;
  for (size_t r = 1; r < records.size(); ++r) {
    if (!records[r][0].empty()) stems.insert(fs::path(records[r][0]).stem().string());
  }
  std::vector<BatchRow> rows;
  for (size_t r = 1; r < records.size(); ++r) {
    const std::vector<std::string>& fields = records[r];
    BatchRow row;
    row.row = int(r);
    if (fields[0].empty()) {
      row.error = "the row has no photo";
    } else {
      row.output = output / item_name(fs::path(fields[0]).stem().string(), row.row, stems, taken);
      if (fields.size() > kColumns) {
        row.error = "the row has " + std::to_string(fields.size()) + " fields, at most " +
                    std::to_string(kColumns) +
                    " (photo,mask,class,camera; quote a path that holds a comma)";
      } else {
        read_fields(fields, folder, row);
      }
    }
    rows.push_back(row);
  }
  return rows;
}

}  // namespace meshinv::reconstruction
