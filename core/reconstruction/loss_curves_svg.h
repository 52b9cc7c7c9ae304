#pragma once
// Loss curves as hand-written SVG: named polylines over the iteration, on a log or a linear
// scale, with optional dashed separators. Used for the inversion (total and weighted terms per
// iteration, stages separated) and for GAN training (discriminator and generator losses).
#include <string>
#include <utility>
#include <vector>

#include "core/inversion/inverter.h"
#include "core/loss/loss_options.h"

namespace meshinv::reconstruction {

struct CurveSeries {
  std::string name, colour;
  std::vector<std::pair<double, double>> points;  // (iteration, value)
};

// `separators`: x positions of dashed vertical lines. On a log scale, values ≤ 0 are skipped.
std::string curves_svg(const std::vector<CurveSeries>& series,
                       const std::vector<double>& separators, const std::string& x_label,
                       bool log_scale);

// The inversion's curves: total and each enabled weighted term, stages separated.
std::string loss_curves_svg(const std::vector<inversion::StageLog>& stages,
                            const loss::LossOptions& weights);

}  // namespace meshinv::reconstruction
