#include "core/reconstruction/staging_folder.h"

#include <unistd.h>

#include "geometry/error.h"

namespace meshinv::reconstruction {

namespace fs = std::filesystem;

StagingFolder::StagingFolder(const fs::path& output) : output_(output) {
  std::error_code error;
  created_ = !fs::exists(output, error);
  fs::create_directories(output, error);
  if (error || !fs::is_directory(output)) {
    throw file_error(output.string(), "cannot create the output folder" +
                                          (error ? ": " + error.message() : std::string()));
  }
  // The process id keeps two runs writing into one folder apart.
  path_ = output / (".reconstruct-partial-" + std::to_string(::getpid()));
  fs::create_directory(path_, error);
  if (error) throw file_error(output.string(), "cannot write here: " + error.message());
}

StagingFolder::~StagingFolder() {
  std::error_code ignored;
  fs::remove_all(path_, ignored);
  if (created_ && !committed_) fs::remove(output_, ignored);  // only if still empty
}

std::string StagingFolder::file(const std::string& name) const { return (path_ / name).string(); }

void StagingFolder::commit() {
  for (const auto& entry : fs::directory_iterator(path_)) {
    std::error_code error;
    fs::rename(entry.path(), output_ / entry.path().filename(), error);
    if (error) {
      throw file_error((output_ / entry.path().filename()).string(),
                       "cannot write: " + error.message());
    }
  }
  committed_ = true;
}

}  // namespace meshinv::reconstruction
