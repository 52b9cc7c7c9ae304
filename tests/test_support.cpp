#include "tests/test_support.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>

#include "geometry/mesh_io.h"

namespace meshinv::test {

std::string data_path(const std::string& relative) {
  return std::string(MESHINV_TEST_DATA_DIR) + "/" + relative;
}

Mesh read_official_template(int rings) {
  return read_mesh(data_path("oracle/templates/uvsphere_" + std::to_string(rings) + "rings.obj"))
      .mesh;
}

ScratchFolder::ScratchFolder() {
  static std::atomic<int> counter{0};
  path_ = std::filesystem::path(MESHINV_TEST_SCRATCH_DIR) /
          ("t" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

ScratchFolder::~ScratchFolder() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::vector<std::string> ScratchFolder::entries() const {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(path_)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<int> match_rows(const MatrixX3fR& a, const MatrixX3fR& b, float tolerance) {
  std::vector<int> match(size_t(a.rows()), -1);
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    Eigen::Index best = 0;
    const float d = (b.rowwise() - a.row(i)).rowwise().squaredNorm().minCoeff(&best);
    if (std::sqrt(d) <= tolerance) match[size_t(i)] = int(best);
  }
  return match;
}

PlanarMap random_map(int channels, int height, int width, std::mt19937& rng) {
  std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
  PlanarMap map(channels, height, width);
  for (Eigen::Index i = 0; i < map.values.size(); ++i) map.values[i] = uniform(rng);
  return map;
}

}  // namespace meshinv::test
