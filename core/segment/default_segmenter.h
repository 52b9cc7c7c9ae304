#pragma once
// Where the segmentation model is found when none is given: the file named by the environment
// variable MESHINV_SEGMENTER, else the installed <prefix>/share/meshinv/models/isnet.safetensors,
// else the source tree's data/models/isnet.safetensors, where scripts/fetch-segmenter.sh (run by
// scripts/setup.sh) writes it. The model is never committed or installed by the build (its package
// is AGPL-3.0, docs/segmentation.md): it is fetched at set-up.
#include <string>
#include <vector>

namespace meshinv::segment {

inline constexpr char kSegmenterEnvironmentVariable[] = "MESHINV_SEGMENTER";
inline constexpr char kSegmenterFileName[] = "isnet.safetensors";

// Where the model is looked for, in order (MESHINV_SEGMENTER only when set).
std::vector<std::string> default_segmenter_candidates();

// The first candidate that exists. Throws meshinv::Error listing the places looked at and naming
// scripts/fetch-segmenter.sh when none does, and naming the file when MESHINV_SEGMENTER is set to
// one that does not exist.
std::string default_segmenter_path();

}  // namespace meshinv::segment
