#include "tools/shard.h"

#include <stdexcept>

#include "geometry/error.h"

namespace meshinv::cli {

std::pair<int, int> parse_shard(const std::string& text) {
  const size_t slash = text.find('/');
  try {
    if (slash != std::string::npos) {
      size_t a = 0, b = 0;
      const int i = std::stoi(text.substr(0, slash), &a);
      const int n = std::stoi(text.substr(slash + 1), &b);
      if (a == slash && b == text.size() - slash - 1 && n >= 1 && i >= 0 && i < n) return {i, n};
    }
  } catch (const std::exception&) {
  }
  throw Error("option --shard expects i/N with 0 <= i < N, got '" + text + "'");
}

}  // namespace meshinv::cli
