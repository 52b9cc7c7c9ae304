#pragma once
// A command's output folder, created with its missing parents on construction. Unless keep() is
// called (the command's files are in place), the folders it created are removed again if empty,
// so a failed command leaves no empty folders behind.
#include <string>
#include <vector>

namespace meshinv {

class OutputFolder {
 public:
  // Throws meshinv::Error naming `path` when it cannot be created (a file in the way, no
  // permission), instead of std::filesystem's exception.
  explicit OutputFolder(const std::string& path);
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;
  ~OutputFolder();

  void keep() { created_.clear(); }

 private:
  void remove_created();
  std::vector<std::string> created_;  // deepest first
};

}  // namespace meshinv
