#pragma once
// The one exception type meshinv throws for bad input: its message is a sentence for the user that
// names the file (or the option) and the problem. Front ends print it and exit non-zero.
#include <stdexcept>
#include <string>

namespace meshinv {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "path: problem" — the shape of every file-related message.
inline Error file_error(const std::string& path, const std::string& problem) {
  return Error(path + ": " + problem);
}

}  // namespace meshinv
