#pragma once
// Messages name the user's files, never the temporary names they are written under: a
// StagedOutput file `.<stem>-<n>.partial-<host>-<pid><ext>` (geometry/atomic_output.h) stands for
// `<stem><ext>`, a staging folder `.<name>.reconstruct-partial-<host>-<pid>` beside an output
// folder, or `.reconstruct-partial-<host>-<pid>` inside it (core/reconstruction/staging_folder.h),
// for the output folder `<name>`.
#include <filesystem>
#include <string>

namespace meshinv {

// `text` with every such name (nested ones too) replaced by the user's path it stands for.
std::string with_user_paths(const std::string& text);

// "path: problem" like meshinv::file_error, with the user's paths, from e.g. "filesystem error:
// cannot create directories: Not a directory [a/file/x]": a folder that cannot be made or read is
// the user's problem, not a bug.
std::string filesystem_error_message(const std::filesystem::filesystem_error& error);

}  // namespace meshinv
