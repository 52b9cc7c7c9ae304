#include "core/loss/silhouette_baselines.h"

#include <string>

#include "core/loss/loss_options.h"
#include "geometry/error.h"

namespace meshinv::loss {

namespace {

// True when the target mask has no foreground: the result is then the empty-input value.
bool check_and_prepare(const Image& soft_mask, const Image& target_mask, const char* name,
                       ImageLossValue& r) {
  if (soft_mask.channels != 1 || target_mask.channels < 1 || soft_mask.width != target_mask.width ||
      soft_mask.height != target_mask.height) {
    throw Error(std::string(name) + ": the soft mask is " + std::to_string(soft_mask.width) + "x" +
                std::to_string(soft_mask.height) + "x" + std::to_string(soft_mask.channels) +
                ", the target mask " + std::to_string(target_mask.width) + "x" +
                std::to_string(target_mask.height) + "x" + std::to_string(target_mask.channels) +
                " (expected the same size, 1 channel)");
  }
  r.gradient = Image(soft_mask.width, soft_mask.height, 1);
  double target_sum = 0;
  for (int y = 0; y < target_mask.height; ++y) {
    for (int x = 0; x < target_mask.width; ++x) target_sum += target_mask.at(x, y, 0);
  }
  if (target_sum > 0) return false;
  r.value = kEmptyInputLoss;
  r.warning = std::string(name) + ": the target mask is empty; loss set to 1e4";
  return true;
}

}  // namespace

ImageLossValue iou_mask_loss(const Image& soft_mask, const Image& target_mask) {
  ImageLossValue r;
  if (check_and_prepare(soft_mask, target_mask, "IoU mask loss", r)) return r;
  double intersection = 0, total = 0;
  for (int y = 0; y < soft_mask.height; ++y) {
    for (int x = 0; x < soft_mask.width; ++x) {
      const double s = soft_mask.at(x, y, 0), m = target_mask.at(x, y, 0);
      intersection += s * m;
      total += s + m;
    }
  }
  const double union_ = total - intersection;
  r.value = 1 - intersection / union_;
  // d(I/U)/dS = (M·U − I·(1 − M)) / U².
  for (int y = 0; y < soft_mask.height; ++y) {
    for (int x = 0; x < soft_mask.width; ++x) {
      const double m = target_mask.at(x, y, 0);
      r.gradient.at(x, y, 0) = float(-(m * union_ - intersection * (1 - m)) / (union_ * union_));
    }
  }
  return r;
}

ImageLossValue l1_mask_loss(const Image& soft_mask, const Image& target_mask) {
  ImageLossValue r;
  if (check_and_prepare(soft_mask, target_mask, "L1 mask loss", r)) return r;
  const double n = double(soft_mask.width) * soft_mask.height;
  double sum = 0;
  for (int y = 0; y < soft_mask.height; ++y) {
    for (int x = 0; x < soft_mask.width; ++x) {
      const double d = double(soft_mask.at(x, y, 0)) - target_mask.at(x, y, 0);
      sum += std::abs(d);
      r.gradient.at(x, y, 0) = float((d > 0) - (d < 0)) / float(n);
    }
  }
  r.value = sum / n;
  return r;
}

}  // namespace meshinv::loss
