#include "core/dataset/split.h"

#include "geometry/error.h"

namespace meshinv::dataset {

Split parse_split(const std::string& text) {
  if (text == "train") return Split::train;
  if (text == "val") return Split::val;
  if (text == "all") return Split::all;
  throw Error("option --split must be train, val or all, got '" + text + "'");
}

const char* split_name(Split split) {
  switch (split) {
    case Split::train:
      return "train";
    case Split::val:
      return "val";
    case Split::all:
      break;
  }
  return "all";
}

bool in_split(Split split, const std::string& row_split) {
  return split == Split::all || row_split == split_name(split);
}

}  // namespace meshinv::dataset
