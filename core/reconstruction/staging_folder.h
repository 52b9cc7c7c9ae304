#pragma once
// An output folder whose files appear together or not at all: they are written into a hidden
// staging folder inside it, renamed into place by commit(), and removed (with the output folder,
// if this created it and it is still empty) when the staging folder goes out of scope uncommitted.
#include <filesystem>
#include <string>

namespace meshinv::reconstruction {

class StagingFolder {
 public:
  // Creates `output` (and its parents) if needed and the staging folder inside it. Throws
  // meshinv::Error naming `output` when either cannot be created.
  explicit StagingFolder(const std::filesystem::path& output);
  StagingFolder(const StagingFolder&) = delete;
  StagingFolder& operator=(const StagingFolder&) = delete;
  ~StagingFolder();

  const std::filesystem::path& output() const { return output_; }
  // Where to write the file that will be `output/name`.
  std::string file(const std::string& name) const;
  // Moves every staged file into the output folder. Throws meshinv::Error naming the file whose
  // rename failed.
  void commit();

 private:
  std::filesystem::path output_, path_;
  bool created_ = false, committed_ = false;
};

}  // namespace meshinv::reconstruction
