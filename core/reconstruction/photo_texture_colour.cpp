#include "core/reconstruction/photo_texture_colour.h"

#include <algorithm>

#include "geometry/error.h"

namespace meshinv::reconstruction {
namespace {

struct Moments {
  Eigen::Array3d mean = Eigen::Array3d::Zero(), deviation = Eigen::Array3d::Zero();
};

Moments weighted_moments(const std::vector<Eigen::Array3f>& colours,
                         const std::vector<float>& weights, double total) {
  Moments m;
  for (size_t i = 0; i < colours.size(); ++i) m.mean += weights[i] * colours[i].cast<double>();
  m.mean /= total;
  for (size_t i = 0; i < colours.size(); ++i) {
    m.deviation += weights[i] * (colours[i].cast<double>() - m.mean).square();
  }
  m.deviation = (m.deviation / total).sqrt();
  return m;
}

}  // namespace

ColourTransfer match_colour_statistics(const std::vector<Eigen::Array3f>& source,
                                       const std::vector<Eigen::Array3f>& target,
                                       const std::vector<float>& weights) {
  if (source.size() != target.size() || source.size() != weights.size()) {
    throw Error("colour matching: " + std::to_string(source.size()) + " source colours, " +
                std::to_string(target.size()) + " target colours and " +
                std::to_string(weights.size()) + " weights");
  }
  double total = 0;
  for (const float w : weights) total += w;
  ColourTransfer transfer;
  if (!(total > 0)) return transfer;
  const Moments from = weighted_moments(source, weights, total);
  const Moments to = weighted_moments(target, weights, total);
  for (int c = 0; c < 3; ++c) {
    // A flat source channel (deviation 0) keeps its contrast (none) and only moves.
    const double gain = from.deviation[c] > 0 ? to.deviation[c] / from.deviation[c] : 1.0;
    transfer.gain[c] = std::clamp(float(gain), 1.0f / kMaxColourGain, kMaxColourGain);
    transfer.offset[c] = float(to.mean[c] - transfer.gain[c] * from.mean[c]);
  }
  return transfer;
}

}  // namespace meshinv::reconstruction
