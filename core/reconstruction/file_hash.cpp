#include "core/reconstruction/file_hash.h"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <vector>

#include "geometry/error.h"

namespace meshinv::reconstruction {

std::string file_hash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw file_error(path, "cannot read the file to hash it");
  std::uint64_t hash = 0xcbf29ce484222325ull;  // FNV-1a 64 offset basis and prime
  std::vector<char> buffer(1 << 16);
  while (in) {
    in.read(buffer.data(), std::streamsize(buffer.size()));
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      hash = (hash ^ std::uint8_t(buffer[size_t(i)])) * 0x100000001b3ull;
    }
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

}  // namespace meshinv::reconstruction
