#include "core/loss/texture_l1.h"

#include <cmath>
#include <string>

#include "core/loss/loss_options.h"
#include "geometry/error.h"

namespace meshinv::loss {

ImageLossValue l1_texture_loss(const Image& rendered, const Image& target,
                               const Image& target_mask) {
  if (rendered.width != target.width || rendered.height != target.height ||
      rendered.channels != target.channels || rendered.channels < 1 ||
      target_mask.width != rendered.width || target_mask.height != rendered.height ||
      target_mask.channels < 1) {
    throw Error("L1 texture loss: the rendered image (" + std::to_string(rendered.width) + "x" +
                std::to_string(rendered.height) + "x" + std::to_string(rendered.channels) +
                "), the target image (" + std::to_string(target.width) + "x" +
                std::to_string(target.height) + "x" + std::to_string(target.channels) +
                ") and the target mask (" + std::to_string(target_mask.width) + "x" +
                std::to_string(target_mask.height) + ") must have the same size");
  }
  ImageLossValue r;
  r.gradient = Image(rendered.width, rendered.height, rendered.channels);
  double weight_sum = 0;
  for (int y = 0; y < rendered.height; ++y) {
    for (int x = 0; x < rendered.width; ++x) weight_sum += target_mask.at(x, y, 0);
  }
  if (!(weight_sum > 0)) {
    r.value = kEmptyInputLoss;
    r.warning = "L1 texture loss: the target mask is empty; loss set to 1e4";
    return r;
  }
  const double scale = 1.0 / (weight_sum * rendered.channels);
  double sum = 0;
  for (int y = 0; y < rendered.height; ++y) {
    for (int x = 0; x < rendered.width; ++x) {
      const double m = target_mask.at(x, y, 0);
      for (int c = 0; c < rendered.channels; ++c) {
        const double d = double(rendered.at(x, y, c)) - target.at(x, y, c);
        sum += m * std::abs(d);
        r.gradient.at(x, y, c) = float(m * scale * ((d > 0) - (d < 0)));
      }
    }
  }
  r.value = sum * scale;
  return r;
}

}  // namespace meshinv::loss
