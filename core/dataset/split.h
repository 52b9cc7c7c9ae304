#pragma once
// Which part of a dataset a command works on: the train assets, the val assets, or all of them
// (docs/datasets.md: the split is by asset, never by image). Every front end's --split option
// parses through parse_split, so the accepted words and the error are the same everywhere.
#include <string>

namespace meshinv::dataset {

enum class Split { train, val, all };

// "train", "val" or "all"; anything else is a meshinv::Error naming the option and the text.
Split parse_split(const std::string& text);

// The word parse_split reads back: "train", "val" or "all".
const char* split_name(Split split);

// Whether a manifest row or asset whose own split is `row_split` (train or val) is part of
// `split`.
bool in_split(Split split, const std::string& row_split);

}  // namespace meshinv::dataset
