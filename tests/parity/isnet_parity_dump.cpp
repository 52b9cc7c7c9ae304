// Runs our IS-Net on an input for reference_isnet.py to compare with PyTorch (or ONNX Runtime):
//   isnet_parity_dump MODEL.safetensors INPUT.npy OUTPUT.npy
//       INPUT: N × 3 × H × W float32, already normalised; OUTPUT: the sigmoid map.
//   isnet_parity_dump --photo PHOTO SIZE INPUT.npy
//       writes the network input for a real photo: resized to SIZE × SIZE (OpenImageIO's
//       filtered resize), RGB, (v − 128) / 256 of 8-bit values v.
// Exits 77 (ctest's skip) when MODEL does not exist, saying so: the real model is fetched at
// set-up, and CI runs the tiny random-weights model instead.
#include <filesystem>
#include <iostream>

#include "core/reconstruction/resize_image.h"
#include "core/segment/isnet.h"
#include "geometry/error.h"
#include "geometry/image_io.h"
#include "geometry/npy.h"

using namespace meshinv;

namespace {

constexpr int kSkip = 77;

void write_photo_input(const std::string& photo, int size, const std::string& path) {
  const Image resized = reconstruction::resize_image(read_image(photo), size, size);
  if (resized.channels < 3) throw file_error(photo, "not an RGB photo");
  NpyArray<float> input{{1, 3, size_t(size), size_t(size)}, {}};
  input.values.resize(3 * size_t(size) * size_t(size));
  for (int c = 0; c < 3; ++c) {
    for (int y = 0; y < size; ++y) {
      for (int x = 0; x < size; ++x) {
        input.values[(size_t(c) * size + y) * size + x] =
            (resized.at(x, y, c) * 255.0f - 128.0f) / 256.0f;
      }
    }
  }
  write_npy(path, input);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc == 5 && std::string(argv[1]) == "--photo") {
      write_photo_input(argv[2], std::stoi(argv[3]), argv[4]);
      return 0;
    }
    if (argc != 4) {
      std::cerr << "usage: isnet_parity_dump MODEL.safetensors INPUT.npy OUTPUT.npy\n"
                   "       isnet_parity_dump --photo PHOTO SIZE INPUT.npy\n";
      return 2;
    }
    if (!std::filesystem::exists(argv[1])) {
      std::cout << "skipped: " << argv[1] << " does not exist (scripts/fetch-segmenter.sh)\n";
      return kSkip;
    }
    segment::IsNet net(argv[1]);
    const NpyArray<float> input = read_npy_float32(argv[2]);
    if (input.shape.size() != 4) throw file_error(argv[2], "not an N × C × H × W array");
    nn::Tensor x(int(input.shape[0]), int(input.shape[1]), int(input.shape[2]),
                 int(input.shape[3]));
    std::copy(input.values.begin(), input.values.end(), x.data());
    const nn::Tensor& y = net.forward(x);
    write_npy(argv[3], {{size_t(y.n()), size_t(y.c()), size_t(y.h()), size_t(y.w())},
                        std::vector<float>(y.data(), y.data() + y.size())});
    return 0;
  } catch (const Error& e) {
    std::cerr << "isnet_parity_dump: " << e.what() << "\n";
    return 1;
  }
}
