#include "geometry/user_paths.h"

#include <regex>

namespace meshinv {

std::string with_user_paths(const std::string& text) {
  // A name starts a path component: at the start, after '/', a space, a quote or a bracket.
  static const std::regex staged_file(R"((^|[/\s"'(\[])\.([^/\s"']*?)-\d+\.partial-[\w.]+-\d+)");
  static const std::regex folder_beside(
      R"((^|[/\s"'(\[])\.([^/\s"']+?)\.reconstruct-(partial|replaced)-[\w.]+-\d+)");
  static const std::regex folder_inside(R"(/\.reconstruct-partial-[\w.]+-\d+(/|$))");
  std::string result = text;
  for (int pass = 0; pass < 4; ++pass) {  // a staged file of a staged file: one level per pass
    std::string next = std::regex_replace(result, folder_beside, "$1$2");
    next = std::regex_replace(next, folder_inside, "$1");
    next = std::regex_replace(next, staged_file, "$1$2");
    if (next == result) break;
    result = next;
  }
  return result;
}

}  // namespace meshinv
