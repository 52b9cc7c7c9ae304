#include "core/segment/default_segmenter.h"

#include <cstdlib>
#include <filesystem>

#include "geometry/error.h"

// Set by core/CMakeLists.txt: the installed models folder and the source tree's data/models.
#ifndef MESHINV_INSTALLED_MODELS_DIR
#error "MESHINV_INSTALLED_MODELS_DIR must be defined"
#endif
#ifndef MESHINV_SOURCE_SEGMENTER_DIR
#error "MESHINV_SOURCE_SEGMENTER_DIR must be defined"
#endif

namespace meshinv::segment {

namespace fs = std::filesystem;

namespace {

const char* segmenter_variable() {
  const char* value = std::getenv(kSegmenterEnvironmentVariable);
  return value != nullptr && *value != '\0' ? value : nullptr;
}

}  // namespace

std::vector<std::string> default_segmenter_candidates() {
  std::vector<std::string> candidates;
  if (const char* value = segmenter_variable()) candidates.emplace_back(value);
  candidates.push_back((fs::path(MESHINV_INSTALLED_MODELS_DIR) / kSegmenterFileName).string());
  candidates.push_back((fs::path(MESHINV_SOURCE_SEGMENTER_DIR) / kSegmenterFileName).string());
  return candidates;
}

std::string default_segmenter_path() {
  if (const char* value = segmenter_variable()) {
    std::error_code error;
    if (!fs::is_regular_file(value, error)) {
      throw file_error(value, std::string("no such segmentation model (named by ") +
                                  kSegmenterEnvironmentVariable + ")");
    }
    return value;
  }
  std::string looked_at;
  for (const std::string& candidate : default_segmenter_candidates()) {
    std::error_code error;
    if (fs::is_regular_file(candidate, error)) return candidate;
    looked_at += (looked_at.empty() ? "" : ", ") + candidate;
  }
  throw Error(std::string("no segmentation model found (looked at ") +
              kSegmenterEnvironmentVariable + ", " + looked_at +
              "): run scripts/fetch-segmenter.sh, which downloads IS-Net and writes " +
              "data/models/isnet.safetensors");
}

}  // namespace meshinv::segment
