#include "core/reconstruction/loss_curves_svg.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <limits>
#include <sstream>

namespace meshinv::reconstruction {
namespace {

constexpr double kWidth = 720, kHeight = 400;
constexpr double kLeft = 70, kRight = 150, kTop = 20, kBottom = 40;

struct Curve {
  std::string name, colour;
  std::function<double(const inversion::LossTerms&)> value;
};

}  // namespace

std::string loss_curves_svg(const std::vector<inversion::StageLog>& stages,
                            const loss::LossOptions& weights) {
  std::vector<Curve> curves = {{"total", "#000000", [](const auto& t) { return t.total; }}};
  if (weights.chamfer_mask.enabled) {
    const double w = weights.chamfer_mask.weight;
    curves.push_back({"mask ×" + std::to_string(int(w)), "#d62728",
                      [w](const auto& t) { return w * t.chamfer_mask; }});
  }
  if (weights.chamfer_texture_pixel.enabled) {
    const double w = weights.chamfer_texture_pixel.weight;
    curves.push_back(
        {"pixel texture", "#1f77b4", [w](const auto& t) { return w * t.chamfer_texture_pixel; }});
  }
  if (weights.latent.enabled) {
    const double w = weights.latent.weight;
    curves.push_back({"latent", "#2ca02c", [w](const auto& t) { return w * t.latent; }});
  }
  if (weights.smoothness.enabled) {
    const double w = weights.smoothness.weight;
    curves.push_back({"smoothness", "#9467bd", [w](const auto& t) { return w * t.smoothness; }});
  }
  std::vector<inversion::LossTerms> all;
  std::vector<size_t> boundaries;
  for (const inversion::StageLog& stage : stages) {
    all.insert(all.end(), stage.losses.begin(), stage.losses.end());
    boundaries.push_back(all.size());
  }
  double low = std::numeric_limits<double>::infinity(), high = 0;
  for (const auto& terms : all) {
    for (const Curve& curve : curves) {
      const double v = curve.value(terms);
      if (v > 0 && std::isfinite(v)) low = std::min(low, v), high = std::max(high, v);
    }
  }
  if (!(high > 0)) low = 1e-3, high = 1;
  const double log_low = std::floor(std::log10(low)), log_high = std::ceil(std::log10(high));
  const double span = std::max(1.0, log_high - log_low);
  const double plot_w = kWidth - kLeft - kRight, plot_h = kHeight - kTop - kBottom;
  const double count = std::max<double>(1, double(all.size()) - 1);
  auto x_of = [&](double i) { return kLeft + plot_w * i / count; };
  auto y_of = [&](double v) { return kTop + plot_h * (1 - (std::log10(v) - log_low) / span); };

  std::ostringstream svg;
  svg << std::fixed << std::setprecision(2);
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\"" << kHeight
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<rect x=\"" << kLeft << "\" y=\"" << kTop << "\" width=\"" << plot_w << "\" height=\""
      << plot_h << "\" fill=\"none\" stroke=\"#888\"/>\n";
  for (double e = log_low; e <= log_low + span; e += 1) {
    const double y = y_of(std::pow(10.0, e));
    svg << "<line x1=\"" << kLeft << "\" x2=\"" << kLeft + plot_w << "\" y1=\"" << y << "\" y2=\""
        << y << "\" stroke=\"#eee\"/>\n"
        << "<text x=\"" << kLeft - 6 << "\" y=\"" << y + 4 << "\" text-anchor=\"end\">1e" << int(e)
        << "</text>\n";
  }
  for (size_t s = 0; s + 1 < boundaries.size(); ++s) {
    const double x = x_of(double(boundaries[s]) - 0.5);
    svg << "<line x1=\"" << x << "\" x2=\"" << x << "\" y1=\"" << kTop << "\" y2=\""
        << kTop + plot_h << "\" stroke=\"#999\" stroke-dasharray=\"4 3\"/>\n";
  }
  svg << "<text x=\"" << kLeft + plot_w / 2 << "\" y=\"" << kHeight - 10
      << "\" text-anchor=\"middle\">iteration (" << stages.size() << " stages)</text>\n";
  for (size_t c = 0; c < curves.size(); ++c) {
    const Curve& curve = curves[c];
    svg << "<polyline fill=\"none\" stroke=\"" << curve.colour
        << "\" stroke-width=\"1.5\" points=\"";
    for (size_t i = 0; i < all.size(); ++i) {
      const double v = curve.value(all[i]);
      if (v > 0 && std::isfinite(v)) svg << x_of(double(i)) << "," << y_of(v) << " ";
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

}  // namespace meshinv::reconstruction
