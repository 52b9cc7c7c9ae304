#pragma once
// Curves as hand-written SVG: named polylines over the iteration, on a log or a linear scale, with
// optional dashed separators and a legend. The shared drawing of the inversion's loss curves
// (loss_curves_svg.h) and GAN training's (training_curves_svg.h).
#include <string>
#include <utility>
#include <vector>

namespace meshinv::plot {

struct CurveSeries {
  std::string name, colour;                       // legend text; SVG colour ("#rrggbb")
  std::vector<std::pair<double, double>> points;  // (iteration, value)
};

// `separators`: x positions of dashed vertical lines. On a log scale, values ≤ 0 are skipped;
// non-finite values are always skipped.
std::string curves_svg(const std::vector<CurveSeries>& series,
                       const std::vector<double>& separators, const std::string& x_label,
                       bool log_scale);

}  // namespace meshinv::plot
