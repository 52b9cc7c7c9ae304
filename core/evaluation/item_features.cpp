#include "core/evaluation/item_features.h"

#include "core/evaluation/fid_protocol.h"
#include "core/evaluation/inception_features.h"
#include "geometry/error.h"
#include "geometry/npy.h"

namespace meshinv::evaluation {

void write_item_features(const std::string& path, const Eigen::MatrixXf& features) {
  NpyArray<float> a;
  a.shape = {size_t(features.rows()), size_t(features.cols())};
  a.values.reserve(size_t(features.size()));
  for (Eigen::Index r = 0; r < features.rows(); ++r) {
    for (Eigen::Index c = 0; c < features.cols(); ++c) a.values.push_back(features(r, c));
  }
  write_npy(path, a);
}

Eigen::MatrixXf read_item_features(const std::string& path) {
  const NpyArray<float> a = read_npy_float32(path);
  if (a.shape.size() != 2 || a.shape[0] != size_t(kFidRowsPerItem) ||
      a.shape[1] != size_t(kInceptionFeatureSize)) {
    throw file_error(path, "is not a " + std::to_string(kFidRowsPerItem) + " × " +
                               std::to_string(kInceptionFeatureSize) + " feature matrix");
  }
  Eigen::MatrixXf m(kFidRowsPerItem, kInceptionFeatureSize);
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) m(r, c) = a.values[size_t(r * m.cols() + c)];
  }
  return m;
}

}  // namespace meshinv::evaluation
