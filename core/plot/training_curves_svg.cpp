#include "core/plot/training_curves_svg.h"

#include "core/plot/curves_svg.h"

namespace meshinv::plot {
namespace {

CurveSeries window_means(const std::string& name, const std::string& colour,
                         const IterationValues& steps, int window) {
  CurveSeries series{name, colour, {}};
  double sum = 0;
  int count = 0;
  for (const auto& [iteration, value] : steps) {
    sum += value;
    ++count;
    if (count == window) {
      series.points.emplace_back(iteration, sum / count);
      sum = 0, count = 0;
    }
  }
  return series;
}

}  // namespace

std::string training_curves_svg(const TrainingLosses& losses, int window) {
  const std::vector<CurveSeries> series = {
      window_means("UV D real", "#1f77b4", losses.uv_real, window),
      window_means("UV D fake", "#ff7f0e", losses.uv_fake, window),
      window_means("patch D real", "#2ca02c", losses.patch_real, window),
      window_means("patch D fake", "#d62728", losses.patch_fake, window),
      window_means("G uv", "#9467bd", losses.generator_uv, window),
      window_means("G patch", "#8c564b", losses.generator_patch, window),
  };
  return curves_svg(series, {},
                    "iteration (means over " + std::to_string(window) + " steps of a kind)", false);
}

}  // namespace meshinv::plot
