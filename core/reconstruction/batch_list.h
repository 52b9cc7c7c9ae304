#pragma once
// The list of `meshinv reconstruct --batch`: CSV rows `photo,mask,class,camera` after a header
// (RFC 4180 through geometry/csv.h: a quoted field may hold commas and quotes; mask, class and
// camera may be empty or left off the end of a row), relative paths against the list's folder.
//
// Item folders: row r's is `<output>/<photo stem>`, or `<output>/<photo stem>-<r>` when an
// earlier row has that stem (rows 1 `a/car.png` and 2 `b/car.png` → `car`, `car-2`); should that
// name be taken too, or be another row's photo stem, `-2`, `-3`, … follow. Names depend only on
// the list, so a resumed run finds the same folders; a row inserted before a duplicate renames it.
//
// A bad row (no photo, more than four fields, a class that is not an integer) is that row's
// failure, with its reason, never the whole list's.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace meshinv::reconstruction {

struct BatchRow {
  int row = 0;  // in the list, 1 = the first after the header
  std::string photo;
  std::optional<std::string> mask, camera;
  std::optional<std::int64_t> class_index;
  std::filesystem::path output;  // the item's folder (empty for a row without a photo)
  std::string error;             // why the row cannot run (without "row N"); empty if good
};

// Throws meshinv::Error naming `list` when it cannot be read as CSV (missing, empty, an
// unterminated quote); a bad row becomes that row's error.
std::vector<BatchRow> read_batch_list(const std::string& list, const std::filesystem::path& output);

}  // namespace meshinv::reconstruction
