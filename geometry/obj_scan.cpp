#include "geometry/obj_scan.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "geometry/error.h"

namespace meshinv {
namespace {

// OBJ indices are 1-based, negative ones count back from the last element so far; 0 is none.
int resolve_index(long index, int count) {
  if (index > 0 && index <= count) return int(index) - 1;
  if (index < 0 && -index <= count) return count + int(index);
  return -1;
}

// One `f` corner, "v", "v/vt", "v//vn" or "v/vt/vn": its vertex (0-based) after checking it and
// its texture index against the counts so far.
int corner_vertex(const std::string& corner, int vertices, int texcoords,
                  const std::string& where) {
  char* end = nullptr;
  const long v = std::strtol(corner.c_str(), &end, 10);
  const int vertex = resolve_index(v, vertices);
  if (end == corner.c_str() || vertex < 0) {
    throw Error(where + ": face corner '" + corner + "' names no vertex of the " +
                std::to_string(vertices) + " before it");
  }
  if (*end == '/' && end[1] != '/' && end[1] != '\0') {
    const long t = std::strtol(end + 1, nullptr, 10);
    if (resolve_index(t, texcoords) < 0) {
      throw Error(where + ": face corner '" + corner + "' names no texture coordinate of the " +
                  std::to_string(texcoords) + " (vt lines) before it");
    }
  }
  return vertex;
}

void check_vertex(std::istringstream& words, int index, const std::string& where) {
  for (int k = 0; k < 3; ++k) {
    std::string word;
    words >> word;
    const double value = std::strtod(word.c_str(), nullptr);
    if (word.empty() || !std::isfinite(value) || std::abs(value) > kMaxVertexCoordinate) {
      throw Error(where + ": vertex " + std::to_string(index) + " has coordinate '" + word +
                  "'; coordinates must be finite numbers within ±1e18");
    }
  }
}

}  // namespace

ObjScan scan_obj(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw file_error(path, "cannot open");
  ObjScan scan;
  int texcoords = 0, line_number = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    const std::string where = path + ": line " + std::to_string(line_number);
    if (keyword == "v") {
      check_vertex(words, scan.vertices++, where);
    } else if (keyword == "vt") {
      ++texcoords;
    } else if (keyword == "f") {
      std::vector<int> corners;
      for (std::string corner; words >> corner;) {
        corners.push_back(corner_vertex(corner, scan.vertices, texcoords, where));
      }
      for (size_t k = 1; k + 1 < corners.size(); ++k) {
        const std::set<int> distinct = {corners[0], corners[k], corners[k + 1]};
        ++scan.triangles;
        if (distinct.size() < 3) ++scan.degenerate_triangles;
      }
    }
  }
  return scan;
}

}  // namespace meshinv
