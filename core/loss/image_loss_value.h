#pragma once
// The value and image gradient of a per-pixel loss (the ablation baselines).
#include <string>

#include "geometry/image_io.h"

namespace meshinv::loss {

struct ImageLossValue {
  double value = 0;
  Image gradient;       // the shape of the differentiated image
  std::string warning;  // set when the target mask is empty (value kEmptyInputLoss, gradient 0)
};

}  // namespace meshinv::loss
