#pragma once
// One evaluated item's Inception features (fid_protocol.h's 26 rows × kInceptionFeatureSize),
// kept in items/<id>/inception_features.npy so that a resumed or sharded run can pool the FID
// over every done item without running Inception again.
#include <Eigen/Core>
#include <string>

namespace meshinv::evaluation {

inline constexpr char kItemFeaturesFile[] = "inception_features.npy";

// Writes `features` as a float32 .npy (row-major rows × cols).
void write_item_features(const std::string& path, const Eigen::MatrixXf& features);

// Throws meshinv::Error naming `path` unless it holds a kFidRowsPerItem × kInceptionFeatureSize
// float32 matrix.
Eigen::MatrixXf read_item_features(const std::string& path);

}  // namespace meshinv::evaluation
