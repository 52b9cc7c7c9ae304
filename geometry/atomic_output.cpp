#include "geometry/atomic_output.h"

#include <unistd.h>

#include <filesystem>
#include <system_error>

#include "geometry/error.h"

namespace meshinv {

namespace fs = std::filesystem;

StagedOutput::~StagedOutput() {
  for (const Entry& entry : entries_) {
    std::error_code ignored;
    fs::remove(entry.temporary, ignored);
  }
}

std::string StagedOutput::stage(const std::string& destination) {
  const fs::path path(destination);
  const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
  if (!fs::is_directory(folder)) {
    throw file_error(destination, "cannot write: folder " + folder.string() + " does not exist");
  }
  const std::string temporary =
      (folder / ("." + path.stem().string() + ".partial-" + std::to_string(::getpid()) + "-" +
                 std::to_string(entries_.size()) + path.extension().string()))
          .string();
  entries_.push_back({temporary, destination});
  return temporary;
}

void StagedOutput::commit() {
  for (const Entry& entry : entries_) {
    std::error_code error;
    fs::rename(entry.temporary, entry.destination, error);
    if (error) throw file_error(entry.destination, "cannot write: " + error.message());
  }
  entries_.clear();
}

}  // namespace meshinv
