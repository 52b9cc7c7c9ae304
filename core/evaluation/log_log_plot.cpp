#include "core/evaluation/log_log_plot.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace meshinv::evaluation {
namespace {

constexpr double kMargin = 0.1;  // of a panel, on every side of the plot area

// Whole decades covering the positive values.
struct Decades {
  double low = 0, high = 1;
  double fraction(double value) const { return (std::log10(value) - low) / (high - low); }
};

Decades decades(const std::vector<double>& values) {
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const double v : values) {
    if (v > 0 && std::isfinite(v)) low = std::min(low, v), high = std::max(high, v);
  }
  if (!(high >= low)) return {};
  Decades d{std::floor(std::log10(low)), std::ceil(std::log10(high))};
  if (d.high <= d.low) d.high = d.low + 1;
  return d;
}

struct Axes {
  Decades x, y;
};

Axes axes(const ScatterSeries& s) {
  std::vector<double> xs, ys;
  for (const auto& [x, y] : s.points) {
    if (x > 0 && y > 0) xs.push_back(x), ys.push_back(y);
  }
  return {decades(xs), decades(ys)};
}

std::array<float, 3> rgb(const std::string& hex) {
  unsigned r = 0, g = 0, b = 0;
  if (hex.size() == 7) std::sscanf(hex.c_str() + 1, "%02x%02x%02x", &r, &g, &b);
  return {float(r) / 255.0f, float(g) / 255.0f, float(b) / 255.0f};
}

void put(Image& image, int x, int y, const std::array<float, 3>& colour) {
  if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
  for (int c = 0; c < 3; ++c) image.at(x, y, c) = colour[size_t(c)];
}

}  // namespace

Image log_log_panels_image(const std::vector<ScatterSeries>& series, int panel) {
  Image image(panel * int(std::max<size_t>(series.size(), 1)), panel, 3);
  std::fill(image.pixels.begin(), image.pixels.end(), 1.0f);
  const double inner = panel * (1 - 2 * kMargin), origin = panel * kMargin;
  const std::array<float, 3> grid{0.85f, 0.85f, 0.85f}, frame{0.3f, 0.3f, 0.3f};
  for (size_t p = 0; p < series.size(); ++p) {
    const ScatterSeries& s = series[p];
    const Axes a = axes(s);
    const int left = int(p) * panel;
    auto column = [&](double fx) { return left + int(std::lround(origin + fx * inner)); };
    auto row = [&](double fy) { return int(std::lround(origin + (1 - fy) * inner)); };
    for (double d = a.x.low; d <= a.x.high + 1e-9; ++d) {
      const int c = column((d - a.x.low) / (a.x.high - a.x.low));
      for (int r = row(1); r <= row(0); ++r) put(image, c, r, d == a.x.low ? frame : grid);
    }
    for (double d = a.y.low; d <= a.y.high + 1e-9; ++d) {
      const int r = row((d - a.y.low) / (a.y.high - a.y.low));
      for (int c = column(0); c <= column(1); ++c) put(image, c, r, d == a.y.low ? frame : grid);
    }
    const std::array<float, 3> colour = rgb(s.colour);
    if (s.line) {
      for (int c = column(0); c <= column(1); ++c) {
        const double lx = a.x.low + (a.x.high - a.x.low) * (c - column(0)) / inner;
        const double fy = (s.line->first * lx + s.line->second - a.y.low) / (a.y.high - a.y.low);
        if (fy >= 0 && fy <= 1) put(image, c, row(fy), {0.0f, 0.0f, 0.0f});
      }
    }
    for (const auto& [x, y] : s.points) {
      if (!(x > 0) || !(y > 0)) continue;
      const int c = column(a.x.fraction(x)), r = row(a.y.fraction(y));
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) put(image, c + dx, r + dy, colour);
      }
    }
  }
  return image;
}

std::string log_log_panels_svg(const std::vector<ScatterSeries>& series,
                               const std::string& x_label) {
  constexpr double kPanel = 360, kLeft = 60, kBottom = 45, kTop = 30, kRight = 15;
  const double width = kPanel * double(std::max<size_t>(series.size(), 1));
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << kPanel
      << "\" font-family=\"sans-serif\" font-size=\"11\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  const double plot_w = kPanel - kLeft - kRight, plot_h = kPanel - kTop - kBottom;
  for (size_t p = 0; p < series.size(); ++p) {
    const ScatterSeries& s = series[p];
    const Axes a = axes(s);
    const double left = double(p) * kPanel + kLeft;
    auto sx = [&](double lx) { return left + plot_w * (lx - a.x.low) / (a.x.high - a.x.low); };
    auto sy = [&](double ly) {
      return kTop + plot_h * (1 - (ly - a.y.low) / (a.y.high - a.y.low));
    };
    svg << "<text x=\"" << left + plot_w / 2
        << "\" y=\"18\" text-anchor=\"middle\" font-size=\"13\">" << s.name;
    if (s.line) svg << " (slope " << std::round(s.line->first * 1000) / 1000 << ")";
    svg << "</text>\n";
    for (double d = a.x.low; d <= a.x.high + 1e-9; ++d) {
      svg << "<line x1=\"" << sx(d) << "\" x2=\"" << sx(d) << "\" y1=\"" << kTop << "\" y2=\""
          << kTop + plot_h << "\" stroke=\"#ddd\"/>\n<text x=\"" << sx(d) << "\" y=\""
          << kTop + plot_h + 14 << "\" text-anchor=\"middle\">1e" << int(d) << "</text>\n";
    }
    for (double d = a.y.low; d <= a.y.high + 1e-9; ++d) {
      svg << "<line x1=\"" << left << "\" x2=\"" << left + plot_w << "\" y1=\"" << sy(d)
          << "\" y2=\"" << sy(d) << "\" stroke=\"#ddd\"/>\n<text x=\"" << left - 4 << "\" y=\""
          << sy(d) + 4 << "\" text-anchor=\"end\">1e" << int(d) << "</text>\n";
    }
    svg << "<text x=\"" << left + plot_w / 2 << "\" y=\"" << kPanel - 8
        << "\" text-anchor=\"middle\">" << x_label << "</text>\n";
    for (const auto& [x, y] : s.points) {
      if (!(x > 0) || !(y > 0)) continue;
      svg << "<circle cx=\"" << sx(std::log10(x)) << "\" cy=\"" << sy(std::log10(y))
          << "\" r=\"1.5\" fill=\"" << s.colour << "\"/>\n";
    }
    if (s.line) {
      const auto [slope, intercept] = *s.line;
      // Clipped to the plot area: the line may leave the y range before the x range ends.
      svg << "<clipPath id=\"plot" << p << "\"><rect x=\"" << left << "\" y=\"" << kTop
          << "\" width=\"" << plot_w << "\" height=\"" << plot_h << "\"/></clipPath>\n"
          << "<line clip-path=\"url(#plot" << p << ")\" x1=\"" << sx(a.x.low) << "\" y1=\""
          << sy(slope * a.x.low + intercept) << "\" x2=\"" << sx(a.x.high) << "\" y2=\""
          << sy(slope * a.x.high + intercept) << "\" stroke=\"black\"/>\n";
    }
    svg << "<rect x=\"" << left << "\" y=\"" << kTop << "\" width=\"" << plot_w << "\" height=\""
        << plot_h << "\" fill=\"none\" stroke=\"#444\"/>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace meshinv::evaluation
