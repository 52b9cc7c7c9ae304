#pragma once
// Log-log scatter plots with fitted lines, one panel per series (each with its own y range), as a
// PNG-ready image (no text: decade grid lines, points, the line; the SVG carries the labels) and
// as SVG with axes labelled by decade.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "geometry/image.h"

namespace meshinv::evaluation {

struct ScatterSeries {
  std::string name;
  std::string colour;                             // "#rrggbb"
  std::vector<std::pair<double, double>> points;  // (x, y); points with x or y ≤ 0 are not drawn
  std::optional<std::pair<double, double>> line;  // (slope, intercept) of log10 y vs log10 x
};

// Panels side by side, each `panel` × `panel` pixels, RGB in [0, 1].
Image log_log_panels_image(const std::vector<ScatterSeries>& series, int panel = 320);

std::string log_log_panels_svg(const std::vector<ScatterSeries>& series,
                               const std::string& x_label);

}  // namespace meshinv::evaluation
