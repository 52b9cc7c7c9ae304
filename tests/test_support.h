#pragma once
// Shared helpers of the test suite: data paths, scratch folders, vertex matching, random fields.
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "geometry/mesh.h"
#include "geometry/mesh_arrays.h"
#include "geometry/planar_map.h"

namespace meshinv::test {

// Path of a file under tests/data.
std::string data_path(const std::string& relative);

// The official ConvMesh template OBJ (tests/data/oracle/templates), read through OpenMesh.
Mesh read_official_template(int rings);

// A fresh, empty folder for one test, removed when the object goes out of scope.
class ScratchFolder {
 public:
  ScratchFolder();
  ~ScratchFolder();
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::vector<std::string> entries() const;  // file names inside, sorted

 private:
  std::filesystem::path path_;
};

// For each row of `a`, the index of the row of `b` within `tolerance` (Euclidean); −1 if none.
std::vector<int> match_rows(const MatrixX3fR& a, const MatrixX3fR& b, float tolerance);

// A map with values uniform in [−1, 1].
PlanarMap random_map(int channels, int height, int width, std::mt19937& rng);

}  // namespace meshinv::test
