#include "core/prior/latent_file.h"

#include <cmath>

#include "geometry/error.h"
#include "geometry/npy.h"

namespace meshinv::prior {

nn::Tensor read_latent_file(const std::string& path, int dim) {
  const NpyArray<float> array = read_npy_float32(path);
  const bool vector = array.shape.size() == 1 && array.shape[0] == size_t(dim);
  const bool row = array.shape.size() == 2 && array.shape[0] == 1 && array.shape[1] == size_t(dim);
  if (!vector && !row) {
    throw file_error(path, "latent code must have shape (" + std::to_string(dim) + ",) or (1, " +
                               std::to_string(dim) + ") for this model");
  }
  nn::Tensor z(1, dim);
  for (int i = 0; i < dim; ++i) {
    const float value = array.values[size_t(i)];
    if (!std::isfinite(value)) throw file_error(path, "latent code is not finite");
    if (std::abs(value) > kMaxLatentMagnitude) {
      throw file_error(path, "latent code component " + std::to_string(i) +
                                 " is outside [-1000, 1000] (codes are drawn from N(0, I))");
    }
    z.data()[i] = value;
  }
  return z;
}

}  // namespace meshinv::prior
