#pragma once
// How a layer reads outside its input along one axis (PyTorch's padding modes). The generator
// pads replicate in x and zero in y (method-reference §2.1), the UV discriminators circular in x
// (§2.2), VGG and the reconstruction encoder zero in both.
#include <string>

namespace meshinv::nn {

enum class PaddingMode { zeros, replicate, circular };

// The input index read for the padded position `i` (may be < 0 or ≥ size) of an axis of `size`
// entries, or −1 where zero padding reads a zero. Circular padding wraps any distance.
inline int padded_source(int i, int size, PaddingMode mode) {
  if (i >= 0 && i < size) return i;
  switch (mode) {
    case PaddingMode::zeros:
      return -1;
    case PaddingMode::replicate:
      return i < 0 ? 0 : size - 1;
    case PaddingMode::circular:
      return ((i % size) + size) % size;
  }
  return -1;
}

// "zeros" / "replicate" / "circular"; parse_padding_mode throws meshinv::Error listing the
// valid names for anything else.
std::string to_string(PaddingMode mode);
PaddingMode parse_padding_mode(const std::string& name);

}  // namespace meshinv::nn
