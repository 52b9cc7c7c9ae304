// Runs our VggFeatures with a converted model on FOLDER/image.npy (H × W × 3) and mask.npy
// (H × W × 1), and backward with upstream.npy (256 × H/4 × W/4); writes ours_features.npy and
// ours_image_gradient.npy for reference_vgg.py to compare. Usage:
//   vgg_parity_dump MODEL.safetensors FOLDER
#include <iostream>

#include "core/loss/vgg_features.h"
#include "geometry/npy.h"
#include "tests/parity/npy_image.h"

using namespace meshinv;

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: vgg_parity_dump MODEL.safetensors FOLDER\n";
    return 2;
  }
  const std::string folder = argv[2];
  loss::VggFeatures vgg(argv[1]);
  const PlanarMap& features = vgg.forward(test::read_npy_image(folder + "/image.npy"),
                                          test::read_npy_image(folder + "/mask.npy"));
  const NpyArray<float> upstream = read_npy_float32(folder + "/upstream.npy");
  PlanarMap gradient(features.channels, features.height, features.width);
  std::copy(upstream.values.begin(), upstream.values.end(), gradient.values.data());
  const Image& image_gradient = vgg.backward(gradient);
  write_npy(folder + "/ours_features.npy",
            {{size_t(features.channels), size_t(features.height), size_t(features.width)},
             std::vector<float>(features.values.data(),
                                features.values.data() + features.values.size())});
  write_npy(
      folder + "/ours_image_gradient.npy",
      {{size_t(image_gradient.height), size_t(image_gradient.width), 3}, image_gradient.pixels});
  return 0;
}
