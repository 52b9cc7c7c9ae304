#pragma once
// The parity dumps' image input: an .npy of H × W × C float32 values (what the reference scripts
// save from NumPy) as an Image.
#include <string>

#include "geometry/image_io.h"
#include "geometry/npy.h"

namespace meshinv::test {

inline Image read_npy_image(const std::string& path) {
  const NpyArray<float> a = read_npy_float32(path);
  Image image(int(a.shape.at(1)), int(a.shape.at(0)), int(a.shape.at(2)));
  image.pixels = a.values;
  return image;
}

}  // namespace meshinv::test
