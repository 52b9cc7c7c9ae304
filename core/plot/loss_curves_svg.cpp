#include "core/plot/loss_curves_svg.h"

#include <functional>

#include "core/plot/curves_svg.h"

namespace meshinv::plot {

std::string loss_curves_svg(const std::vector<inversion::StageLog>& stages,
                            const loss::LossOptions& weights) {
  struct Term {
    std::string name, colour;
    std::function<double(const inversion::LossTerms&)> value;
  };
  std::vector<Term> terms = {{"total", "#000000", [](const auto& t) { return t.total; }}};
  if (weights.chamfer_mask.enabled) {
    const double w = weights.chamfer_mask.weight;
    terms.push_back({"mask ×" + std::to_string(int(w)), "#d62728",
                     [w](const auto& t) { return w * t.chamfer_mask; }});
  }
  if (weights.chamfer_texture_pixel.enabled) {
    const double w = weights.chamfer_texture_pixel.weight;
    terms.push_back(
        {"pixel texture", "#1f77b4", [w](const auto& t) { return w * t.chamfer_texture_pixel; }});
  }
  if (weights.latent.enabled) {
    const double w = weights.latent.weight;
    terms.push_back({"latent", "#2ca02c", [w](const auto& t) { return w * t.latent; }});
  }
  if (weights.smoothness.enabled) {
    const double w = weights.smoothness.weight;
    terms.push_back({"smoothness", "#9467bd", [w](const auto& t) { return w * t.smoothness; }});
  }
  const auto add_baseline = [&](const loss::LossTerm& term, const std::string& name,
                                const std::string& colour, double inversion::LossTerms::*value) {
    if (!term.enabled) return;
    const double w = term.weight;
    terms.push_back({name, colour, [w, value](const auto& t) { return w * (t.*value); }});
  };
  add_baseline(weights.iou_mask, "soft IoU", "#ff7f0e", &inversion::LossTerms::iou_mask);
  add_baseline(weights.l1_mask, "L1 mask", "#8c564b", &inversion::LossTerms::l1_mask);
  add_baseline(weights.l1_texture, "L1 texture", "#17becf", &inversion::LossTerms::l1_texture);
  add_baseline(weights.chamfer_texture_pixel_reverse, "pixel texture photo → render", "#aec7e8",
               &inversion::LossTerms::chamfer_texture_pixel_reverse);
  // The feature term is on only with VGG weights, which the options here do not show: its
  // values do (0 without).
  bool feature = false;
  for (const inversion::StageLog& stage : stages) {
    for (const inversion::LossTerms& t : stage.losses) feature |= t.chamfer_texture_feature != 0;
  }
  if (feature) {
    add_baseline(weights.chamfer_texture_feature, "feature texture", "#e377c2",
                 &inversion::LossTerms::chamfer_texture_feature);
  }
  std::vector<CurveSeries> series;
  for (const Term& term : terms) series.push_back({term.name, term.colour, {}});
  std::vector<double> separators;
  size_t index = 0;
  for (const inversion::StageLog& stage : stages) {
    for (const inversion::LossTerms& t : stage.losses) {
      for (size_t k = 0; k < terms.size(); ++k) {
        series[k].points.emplace_back(double(index), terms[k].value(t));
      }
      ++index;
    }
    separators.push_back(double(index) - 0.5);
  }
  if (!separators.empty()) separators.pop_back();
  return curves_svg(series, separators, "iteration (" + std::to_string(stages.size()) + " stages)",
                    true);
}

}  // namespace meshinv::plot
