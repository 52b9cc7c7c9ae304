#pragma once
// Output files that appear all together or not at all: each is written to a temporary file beside
// its destination, `.<stem>-<n>.partial-<host>-<pid><extension>` (geometry/process_tag.h), and
// renamed into place by commit(); files not committed are removed. The first stage() into a
// folder removes the temporary files that dead processes of this host left there (never another
// host's or a live process's).
#include <string>
#include <vector>

namespace meshinv {

class StagedOutput {
 public:
  StagedOutput() = default;
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;
  ~StagedOutput();

  // Temporary path to write `destination` to. It keeps the destination's extension, so writers
  // that pick the format from the name (OpenImageIO, OpenMesh) still do. Throws meshinv::Error if
  // the destination's folder does not exist.
  std::string stage(const std::string& destination);

  // Renames every staged file to its destination. Throws meshinv::Error naming the file whose
  // rename failed (the others already renamed stay in place).
  void commit();

 private:
  struct Entry {
    std::string temporary, destination;
  };
  std::vector<Entry> entries_;
};

}  // namespace meshinv
