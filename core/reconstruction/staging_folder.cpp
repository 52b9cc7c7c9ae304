#include "core/reconstruction/staging_folder.h"

#include <fcntl.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>

#include "geometry/error.h"
#include "geometry/process_tag.h"

namespace meshinv::reconstruction {
namespace {

namespace fs = std::filesystem;

// The staging folder beside the output folder is `.<name>` + kPartial + tag, the one inside it
// kPartial + tag; an earlier output renamed aside (where there is no atomic exchange) is
// `.<name>` + kReplaced + tag.
constexpr char kPartial[] = ".reconstruct-partial-";
constexpr char kReplaced[] = ".reconstruct-replaced-";

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// Removes what dead processes of this host left in `folder`: staging folders, and earlier outputs
// renamed aside, which go back into their place when it is empty (the process died between the
// two renames of a commit) and are removed otherwise.
void remove_stale_staging(const fs::path& folder) {
  std::error_code error;
  std::vector<fs::path> stale;
  for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] != '.') continue;
    std::string tag = tag_after(name, kPartial);
    if (tag.empty()) tag = tag_after(name, kReplaced);
    if (!tag.empty() && is_dead_local_process(tag)) stale.push_back(it->path());
  }
  for (const fs::path& path : stale) {
    const std::string name = path.filename().string();
    const size_t replaced = name.find(kReplaced);
    std::error_code ignored;
    if (replaced != std::string::npos && replaced > 1) {
      const fs::path place = folder / name.substr(1, replaced - 1);
      if (!fs::exists(fs::symlink_status(place, ignored))) {
        fs::rename(path, place, ignored);
        if (!ignored) continue;
      }
    }
    fs::remove_all(path, ignored);
  }
}

}  // namespace

StagingFolder::StagingFolder(const fs::path& output, FolderContents contents)
    : output_(output), contents_(std::move(contents)) {
  std::error_code error;
  target_ = fs::absolute(output, error).lexically_normal();
  if (!target_.has_filename()) target_ = target_.parent_path();  // "out/"
  const fs::path parent = target_.parent_path();
  for (fs::path p = parent; !fs::exists(p, error) && p.has_relative_path(); p = p.parent_path()) {
    created_.insert(created_.begin(), p);
  }
  const auto fail = [&](const std::string& problem) {
    remove_created_folders();
    return file_error(output_.string(), problem);
  };
  fs::create_directories(parent, error);
  if (error || !fs::is_directory(parent)) {
    throw fail("cannot create the output folder" +
               (error ? ": " + error.message() : std::string(": a parent is not a folder")));
  }
  const fs::file_status status = fs::symlink_status(target_, error);
  if (fs::exists(status) && !fs::is_directory(fs::status(target_, error))) {
    throw fail("cannot create the output folder: a file of that name is in the way");
  }
  remove_stale_staging(parent);
  if (fs::is_directory(status)) remove_stale_staging(target_);

  const std::string tag = process_tag();
  if (can_replace_whole()) {
    path_ = parent / ("." + target_.filename().string() + kPartial + tag);
    beside_ = fs::create_directory(path_, error) && !error;
  }
  if (!beside_) {
    if (!fs::is_directory(target_)) {
      throw fail("cannot create the output folder" + (error ? ": " + error.message() : ""));
    }
    path_ = target_ / (kPartial + tag);
    fs::create_directory(path_, error);
    if (error) throw fail("cannot write here: " + error.message());
  }
}

StagingFolder::~StagingFolder() {
  std::error_code ignored;
  fs::remove_all(path_, ignored);
  if (!committed_) remove_created_folders();
}

std::string StagingFolder::file(const std::string& name) const { return (path_ / name).string(); }

void StagingFolder::commit() {
  if (beside_ && can_replace_whole()) {
    commit_whole();
  } else {
    commit_file_by_file();
  }
  committed_ = true;
}

// Whether the output folder is absent, or a plain folder (not a link, not the working directory)
// holding nothing but files an output of this kind may hold.
bool StagingFolder::can_replace_whole() const {
  std::error_code error;
  if (!target_.has_filename()) return false;  // the root
  const fs::file_status status = fs::symlink_status(target_, error);
  if (!fs::exists(status)) return true;
  if (!fs::is_directory(status) || fs::equivalent(target_, fs::current_path(error), error)) {
    return false;
  }
  std::vector<std::string> staged;
  if (!path_.empty() && beside_) {
    for (fs::directory_iterator it(path_, error), end; !error && it != end; it.increment(error)) {
      staged.push_back(it->path().filename().string());
    }
  }
  for (fs::directory_iterator it(target_, error), end; !error && it != end; it.increment(error)) {
    const std::string name = it->path().filename().string();
    if (!fs::is_regular_file(it->symlink_status(error)) ||
        !(contains(contents_.files, name) || contains(staged, name))) {
      return false;
    }
  }
  return !error;
}

// The staging folder takes the output folder's place in one step; the earlier one is removed.
void StagingFolder::commit_whole() {
  std::error_code error;
  if (!fs::exists(fs::symlink_status(target_, error))) {
    fs::rename(path_, target_, error);
    if (!error) return;  // else another process made the folder meanwhile: exchange with it
  }
  const auto replace_error = [&](int number) {
    return file_error(output_.string(),
                      std::string("cannot replace the earlier output: ") + std::strerror(number));
  };
  if (::renameat2(AT_FDCWD, path_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
    fs::remove_all(path_, error);  // now the earlier output
    return;
  }
  if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP) throw replace_error(errno);
  // No atomic exchange here: the earlier output goes aside, and back if the new one cannot
  // take its place. A death between the two renames is undone by the next run's stale sweep.
  const fs::path aside =
      target_.parent_path() / ("." + target_.filename().string() + kReplaced + process_tag());
  fs::rename(target_, aside, error);
  if (error) throw replace_error(error.value());
  fs::rename(path_, target_, error);
  if (error) {
    std::error_code ignored;
    fs::rename(aside, target_, ignored);
    throw replace_error(error.value());
  }
  fs::remove_all(aside, error);
}

// Into a folder that also holds other files: checked first, the earlier done marker removed, the
// earlier run's files this one does not bring removed, the new files renamed in, marker last.
void StagingFolder::commit_file_by_file() {
  std::error_code error;
  std::vector<std::string> names;
  for (fs::directory_iterator it(path_, error), end; !error && it != end; it.increment(error)) {
    names.push_back(it->path().filename().string());
  }
  if (error) throw file_error(output_.string(), "cannot read the staged files: " + error.message());
  std::stable_partition(names.begin(), names.end(),
                        [&](const std::string& name) { return name != contents_.done_marker; });
  const auto output_file = [&](const std::string& name) { return (output_ / name).string(); };
  for (const std::string& name : names) {
    if (fs::is_directory(fs::symlink_status(target_ / name, error))) {
      throw file_error(output_file(name), "cannot write: a folder of that name is in the way");
    }
  }
  std::vector<std::string> removed;
  if (!contents_.done_marker.empty()) removed.push_back(contents_.done_marker);
  for (const std::string& name : contents_.files) {
    if (!contains(names, name)) removed.push_back(name);
  }
  for (const std::string& name : removed) {
    const fs::file_status status = fs::symlink_status(target_ / name, error);
    if (!fs::is_regular_file(status) && !fs::is_symlink(status)) continue;
    fs::remove(target_ / name, error);
    if (error) {
      throw file_error(output_file(name),
                       "cannot remove the earlier run's file: " + error.message());
    }
  }
  for (const std::string& name : names) {
    fs::rename(path_ / name, target_ / name, error);
    if (error) throw file_error(output_file(name), "cannot write: " + error.message());
  }
}

void StagingFolder::remove_created_folders() {
  std::error_code ignored;
  for (auto it = created_.rbegin(); it != created_.rend(); ++it) fs::remove(*it, ignored);
  created_.clear();
}

bool holds_finished_output(const fs::path& folder, const FolderContents& contents) {
  std::error_code error;
  return !contents.done_marker.empty() && fs::is_regular_file(folder / contents.done_marker, error);
}

}  // namespace meshinv::reconstruction
