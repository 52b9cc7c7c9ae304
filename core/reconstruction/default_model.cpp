#include "core/reconstruction/default_model.h"

#include <cstdlib>
#include <filesystem>

#include "geometry/error.h"

// Set by core/reconstruction/CMakeLists.txt: the installed models folder and the source tree's.
#ifndef MESHINV_INSTALLED_MODELS_DIR
#error "MESHINV_INSTALLED_MODELS_DIR must be defined"
#endif
#ifndef MESHINV_SOURCE_MODELS_DIR
#error "MESHINV_SOURCE_MODELS_DIR must be defined"
#endif

namespace meshinv::reconstruction {

namespace fs = std::filesystem;

namespace {

const char* model_variable() {
  const char* value = std::getenv(kModelEnvironmentVariable);
  return value != nullptr && *value != '\0' ? value : nullptr;
}

}  // namespace

std::vector<std::string> default_model_candidates() {
  std::vector<std::string> candidates;
  if (const char* value = model_variable()) candidates.emplace_back(value);
  candidates.push_back((fs::path(MESHINV_INSTALLED_MODELS_DIR) / kBundledModelName).string());
  candidates.push_back((fs::path(MESHINV_SOURCE_MODELS_DIR) / kBundledModelName).string());
  return candidates;
}

std::string default_model_path() {
  if (const char* value = model_variable()) {
    std::error_code error;
    if (!fs::is_regular_file(value, error)) {
      throw file_error(
          value, std::string("no such model file (named by ") + kModelEnvironmentVariable + ")");
    }
    return value;
  }
  std::string looked_at;
  for (const std::string& candidate : default_model_candidates()) {
    std::error_code error;
    if (fs::is_regular_file(candidate, error)) return candidate;
    looked_at += (looked_at.empty() ? "" : ", ") + candidate;
  }
  throw Error(std::string("no model file given and no bundled model found (looked at ") +
              kModelEnvironmentVariable + ", " + looked_at +
              "): give a generator model (.safetensors)");
}

}  // namespace meshinv::reconstruction
