#include "core/nn/padding.h"

#include "geometry/error.h"

namespace meshinv::nn {

std::string to_string(PaddingMode mode) {
  switch (mode) {
    case PaddingMode::zeros:
      return "zeros";
    case PaddingMode::replicate:
      return "replicate";
    case PaddingMode::circular:
      return "circular";
  }
  return "zeros";
}

PaddingMode parse_padding_mode(const std::string& name) {
  for (const PaddingMode mode :
       {PaddingMode::zeros, PaddingMode::replicate, PaddingMode::circular}) {
    if (name == to_string(mode)) return mode;
  }
  throw Error("unknown padding mode '" + name + "' (valid: zeros, replicate, circular)");
}

}  // namespace meshinv::nn
