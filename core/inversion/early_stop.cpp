#include "core/inversion/early_stop.h"

#include <algorithm>
#include <limits>

namespace meshinv::inversion {

bool stage_has_settled(const std::vector<LossTerms>& losses, double start,
                       const EarlyStopOptions& rule) {
  const size_t count = losses.size(), window = size_t(rule.window);
  if (!rule.enabled || count < 2 * window) return false;
  const auto best = [&losses](size_t first, size_t last) {
    double value = std::numeric_limits<double>::infinity();
    for (size_t i = first; i < last; ++i) value = std::min(value, losses[i].total);
    return value;
  };
  // The best (lowest) of each part, not its mean: a single spike (Adam with β1 = 0 takes some)
  // must not read as a loss that stopped falling.
  const double before = best(0, count - window), recent = best(count - window, count);
  return before - recent < rule.tolerance * (start - std::min(before, recent));
}

}  // namespace meshinv::inversion
