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

std::string filesystem_error_message(const std::filesystem::filesystem_error& error) {
  std::string problem = error.what();
  const std::string prefix = "filesystem error: ";
  if (problem.compare(0, prefix.size(), prefix) == 0) problem.erase(0, prefix.size());
  const size_t paths = problem.find(" [");
  if (paths != std::string::npos) problem.erase(paths);
  if (error.path1().empty()) return problem;
  std::string message = with_user_paths(error.path1().string()) + ": " + problem;
  if (!error.path2().empty()) {
    message += " (with " + with_user_paths(error.path2().string()) + ")";
  }
  return message;
}

}  // namespace meshinv
