#pragma once
// An output folder whose files appear together or not at all, never mixed with an earlier run's.
//
// The files are written into a hidden staging folder beside the output folder,
// `<parent>/.<name>.reconstruct-partial-<host>-<pid>` (geometry/process_tag.h), and commit()
// puts that folder in the output folder's place in one step: rename(2) when there is none, else
// an atomic exchange (renameat2 RENAME_EXCHANGE; where the filesystem lacks it, the earlier folder
// is renamed aside first and put back if the second rename fails), after which the earlier
// folder is removed whole. A reader sees the earlier run or the new one, never a mix, and an
// earlier run's file the new one does not write (z.npy of a GAN run under a no-prior report)
// does not survive. The new folder is a new directory (default permissions; a shell whose working
// directory was the earlier one must cd into it again).
//
// A folder that holds anything other than the files an output of this kind may hold
// (FolderContents::files: a user's own files, a subfolder, `-o .`), that is a symbolic link or the
// working directory, or whose parent cannot be written, is never replaced: the files are then
// staged in `<output>/.reconstruct-partial-<host>-<pid>` and committed one by one. First every
// destination is checked (a folder in a file's place fails the commit before anything changed),
// then the earlier done marker is removed, the listed files of the earlier run that this commit
// does not bring are removed, the new files are renamed in and the done marker comes last; the
// user's other files are left alone. A commit that fails half-way leaves no done marker, so a
// resumed batch redoes the item.
//
// Uncommitted (an error, a Cancelled unwinding after SIGINT/SIGTERM), the staging folder is
// removed with every folder the constructor created, parents included (`-o a/b/c` leaves no a/).
// A process that dies without unwinding leaves its staging folder: the constructor removes those
// of dead processes of this host beside and inside the output folder, never another host's or a
// live process's.
#include <filesystem>
#include <string>
#include <vector>

namespace meshinv::reconstruction {

// What a finished output folder of one kind holds.
struct FolderContents {
  std::vector<std::string> files;  // every file a run of this kind may write
  std::string done_marker;         // one of them whose presence marks the folder finished
};

class StagingFolder {
 public:
  // Creates the output folder's missing parents, removes stale staging folders and creates the
  // staging folder. Throws meshinv::Error naming `output` when a folder cannot be created.
  explicit StagingFolder(const std::filesystem::path& output, FolderContents contents = {});
  StagingFolder(const StagingFolder&) = delete;
  StagingFolder& operator=(const StagingFolder&) = delete;
  ~StagingFolder();

  const std::filesystem::path& output() const { return output_; }
  // Where to write the file that will be `output/name`.
  std::string file(const std::string& name) const;
  // Puts every staged file in the output folder (see above). Throws meshinv::Error naming the
  // output file or folder that could not be written.
  void commit();

 private:
  bool can_replace_whole() const;
  void commit_whole();
  void commit_file_by_file();
  void remove_created_folders();

  std::filesystem::path output_;  // as the caller named it (messages, output())
  std::filesystem::path target_;  // absolute and normal
  std::filesystem::path path_;    // the staging folder
  FolderContents contents_;
  std::vector<std::filesystem::path> created_;  // deepest last
  bool beside_ = false, committed_ = false;
};

// Whether `folder` holds a finished output: its done marker exists (commit() puts it in place
// last, or with everything else at once).
bool holds_finished_output(const std::filesystem::path& folder, const FolderContents& contents);

}  // namespace meshinv::reconstruction
