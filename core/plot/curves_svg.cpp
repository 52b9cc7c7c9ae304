#include "core/plot/curves_svg.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace meshinv::plot {
namespace {

constexpr double kWidth = 720, kHeight = 400;
constexpr double kLeft = 70, kRight = 150, kTop = 20, kBottom = 40;

}  // namespace

std::string curves_svg(const std::vector<CurveSeries>& series,
                       const std::vector<double>& separators, const std::string& x_label,
                       bool log_scale) {
  const auto usable = [&](double v) { return std::isfinite(v) && (!log_scale || v > 0); };
  double low = std::numeric_limits<double>::infinity(), high = -low;
  double x_low = low, x_high = -low;
  for (const CurveSeries& s : series) {
    for (const auto& [x, v] : s.points) {
      if (!usable(v)) continue;
      low = std::min(low, v), high = std::max(high, v);
      x_low = std::min(x_low, x), x_high = std::max(x_high, x);
    }
  }
  if (!(high >= low)) low = log_scale ? 1e-3 : 0, high = 1, x_low = 0, x_high = 1;
  if (x_high <= x_low) x_high = x_low + 1;
  double axis_low, axis_high, tick;
  if (log_scale) {
    axis_low = std::floor(std::log10(low));
    axis_high = std::max(axis_low + 1, std::ceil(std::log10(high)));
    tick = 1;
  } else {
    if (high <= low) high = low + 1;
    tick = std::pow(10.0, std::floor(std::log10((high - low) / 4)));
    axis_low = std::floor(low / tick) * tick;
    axis_high = std::ceil(high / tick) * tick;
    while ((axis_high - axis_low) / tick > 10) tick *= 2;
  }
  const double plot_w = kWidth - kLeft - kRight, plot_h = kHeight - kTop - kBottom;
  auto x_of = [&](double x) { return kLeft + plot_w * (x - x_low) / (x_high - x_low); };
  auto y_of = [&](double v) {
    const double a = log_scale ? std::log10(v) : v;
    return kTop + plot_h * (1 - (a - axis_low) / (axis_high - axis_low));
  };

  std::ostringstream svg;
  svg << std::fixed << std::setprecision(2);
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\"" << kHeight
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<rect x=\"" << kLeft << "\" y=\"" << kTop << "\" width=\"" << plot_w << "\" height=\""
      << plot_h << "\" fill=\"none\" stroke=\"#888\"/>\n";
  for (double a = axis_low; a <= axis_high + 1e-9 * tick; a += tick) {
    const double y = y_of(log_scale ? std::pow(10.0, a) : a);
    std::ostringstream label;
    if (log_scale) {
      label << "1e" << int(std::lround(a));
    } else {
      label << std::setprecision(4) << std::defaultfloat << a;
    }
    svg << "<line x1=\"" << kLeft << "\" x2=\"" << kLeft + plot_w << "\" y1=\"" << y << "\" y2=\""
        << y << "\" stroke=\"#eee\"/>\n"
        << "<text x=\"" << kLeft - 6 << "\" y=\"" << y + 4 << "\" text-anchor=\"end\">"
        << label.str() << "</text>\n";
  }
  for (const double s : separators) {
    const double x = x_of(s);
    svg << "<line x1=\"" << x << "\" x2=\"" << x << "\" y1=\"" << kTop << "\" y2=\""
        << kTop + plot_h << "\" stroke=\"#999\" stroke-dasharray=\"4 3\"/>\n";
  }
  svg << "<text x=\"" << kLeft + plot_w / 2 << "\" y=\"" << kHeight - 10
      << "\" text-anchor=\"middle\">" << x_label << "</text>\n";
  for (size_t c = 0; c < series.size(); ++c) {
    const CurveSeries& curve = series[c];
    svg << "<polyline fill=\"none\" stroke=\"" << curve.colour
        << "\" stroke-width=\"1.5\" points=\"";
    for (const auto& [x, v] : curve.points) {
      if (usable(v)) svg << x_of(x) << "," << y_of(v) << " ";
    }
    svg << "\"/>\n";
    const double y = kTop + 16 + 18 * double(c);
    svg << "<line x1=\"" << kWidth - kRight + 12 << "\" x2=\"" << kWidth - kRight + 32 << "\" y1=\""
        << y - 4 << "\" y2=\"" << y - 4 << "\" stroke=\"" << curve.colour
        << "\" stroke-width=\"2\"/>\n<text x=\"" << kWidth - kRight + 38 << "\" y=\"" << y << "\">"
        << curve.name << "</text>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace meshinv::plot
