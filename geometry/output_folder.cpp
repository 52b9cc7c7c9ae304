#include "geometry/output_folder.h"

#include <filesystem>
#include <system_error>

#include "geometry/error.h"

namespace meshinv {

namespace fs = std::filesystem;

OutputFolder::OutputFolder(const std::string& path) {
  for (fs::path folder = fs::absolute(path).lexically_normal(); !folder.empty();
       folder = folder.parent_path()) {
    std::error_code ignored;
    if (fs::exists(folder, ignored) || folder == folder.parent_path()) break;
    created_.push_back(folder.string());
  }
  std::error_code error;
  fs::create_directories(path, error);
  if (error || !fs::is_directory(path)) {
    remove_created();
    throw file_error(path, "cannot create the output folder (" +
                               (error ? error.message() : std::string("not a folder")) + ")");
  }
}

OutputFolder::~OutputFolder() { remove_created(); }

void OutputFolder::remove_created() {
  for (const std::string& folder : created_) {
    std::error_code ignored;
    fs::remove(folder, ignored);  // removes only an empty folder
  }
  created_.clear();
}

}  // namespace meshinv
