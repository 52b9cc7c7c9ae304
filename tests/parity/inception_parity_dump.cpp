// Runs our InceptionFeatures with a converted model on FOLDER/image_k.npy (H × W × 3 in [0, 1]) at
// the reduced input side and (image 0 only) at 299, and our Fréchet distance on the feature sets
// FOLDER/{few,many}_{a,b}.npy; writes ours_features_{reduced,full}.npy and ours_fid.txt for
// reference_inception.py to compare. Usage:
//   inception_parity_dump MODEL.safetensors FOLDER REDUCED_SIZE
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>

#include "core/evaluation/frechet_distance.h"
#include "core/evaluation/inception_features.h"
#include "geometry/npy.h"
#include "tests/parity/npy_image.h"

using namespace meshinv;

namespace {

Eigen::MatrixXd load_features(const std::string& path) {
  const NpyArray<float> a = read_npy_float32(path);
  Eigen::MatrixXd m(Eigen::Index(a.shape.at(0)), Eigen::Index(a.shape.at(1)));
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) m(r, c) = a.values[size_t(r * m.cols() + c)];
  }
  return m;
}

void write_features(const std::string& path, const Eigen::MatrixXf& features) {
  NpyArray<float> a;
  a.shape = {size_t(features.rows()), size_t(features.cols())};
  for (Eigen::Index r = 0; r < features.rows(); ++r) {
    for (Eigen::Index c = 0; c < features.cols(); ++c) a.values.push_back(features(r, c));
  }
  write_npy(path, a);
}

}  // namespace

int main(int argc, char** argv) try {
  if (argc != 4) {
    std::cerr << "usage: inception_parity_dump MODEL.safetensors FOLDER REDUCED_SIZE\n";
    return 2;
  }
  const std::string folder = argv[2];
  std::vector<Image> images;
  for (int k = 0; std::filesystem::exists(folder + "/image_" + std::to_string(k) + ".npy"); ++k) {
    images.push_back(test::read_npy_image(folder + "/image_" + std::to_string(k) + ".npy"));
  }
  evaluation::InceptionFeatures reduced(argv[1], std::stoi(argv[3]));
  write_features(folder + "/ours_features_reduced.npy", reduced.features(images, 2));
  evaluation::InceptionFeatures full(argv[1]);
  write_features(folder + "/ours_features_full.npy", full.features({images.front()}));

  const Eigen::MatrixXd few_a = load_features(folder + "/few_a.npy");
  const Eigen::MatrixXd few_b = load_features(folder + "/few_b.npy");
  const Eigen::MatrixXd many_a = load_features(folder + "/many_a.npy");
  const Eigen::MatrixXd many_b = load_features(folder + "/many_b.npy");
  // Text with 17 digits: the comparison is tighter than float32 (write_npy's only type).
  std::ofstream fid(folder + "/ours_fid.txt");
  fid << std::setprecision(17) << evaluation::frechet_distance(few_a, few_b) << "\n"
      << evaluation::frechet_distance(evaluation::feature_statistics(few_a),
                                      evaluation::feature_statistics(few_b))
      << "\n"
      << evaluation::frechet_distance(many_a, many_b) << "\n"
      << evaluation::frechet_distance(many_a, many_a) << "\n";
  return 0;
} catch (const std::exception& error) {
  std::cerr << "inception_parity_dump: " << error.what() << "\n";
  return 1;
}
