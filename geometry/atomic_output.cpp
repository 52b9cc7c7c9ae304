#include "geometry/atomic_output.h"

#include <filesystem>
#include <mutex>
#include <set>
#include <system_error>

#include "geometry/error.h"
#include "geometry/process_tag.h"

namespace meshinv {
namespace {

namespace fs = std::filesystem;

// A temporary file is `.<stem>-<n>.partial-<host>-<pid><extension>`.
constexpr char kPartial[] = ".partial-";

// Removes the temporary files dead processes of this host left in `folder`, once per folder and
// process (a dataset render writes thousands of files into one folder).
void sweep_once(const fs::path& folder) {
  static std::mutex mutex;
  static std::set<fs::path> swept;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (!swept.insert(fs::absolute(folder).lexically_normal()).second) return;
  }
  std::error_code error;
  std::vector<fs::path> stale;
  for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] != '.' || !it->is_regular_file(error)) continue;
    const std::string tag = tag_after(name, kPartial);
    const std::string extension = it->path().extension().string();
    if (tag.size() <= extension.size()) continue;
    if (is_dead_local_process(tag.substr(0, tag.size() - extension.size()))) {
      stale.push_back(it->path());
    }
  }
  for (const fs::path& path : stale) fs::remove(path, error);
}

}  // namespace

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
  sweep_once(folder);
  const std::string temporary =
      (folder / ("." + path.stem().string() + "-" + std::to_string(entries_.size()) + kPartial +
                 process_tag() + path.extension().string()))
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
