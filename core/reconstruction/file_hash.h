#pragma once
// A file's identity for reports: 64-bit FNV-1a of its bytes, as 16 hex digits.
#include <string>

namespace meshinv::reconstruction {

// Throws meshinv::Error naming `path` if it cannot be read.
std::string file_hash(const std::string& path);

}  // namespace meshinv::reconstruction
