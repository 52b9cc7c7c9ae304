#include "core/plot/loss_curves_svg.h"

#include <doctest/doctest.h>

#include "core/plot/curves_svg.h"

using namespace meshinv;
using namespace meshinv::plot;

namespace {

inversion::StageLog stage(const std::vector<double>& totals) {
  inversion::StageLog log;
  for (double total : totals) {
    inversion::LossTerms terms;
    terms.total = total;
    terms.chamfer_mask = total / 10, terms.chamfer_texture_pixel = total / 20;
    terms.latent = total / 40, terms.l1_texture = total / 80;
    log.losses.push_back(terms);
  }
  return log;
}

}  // namespace

TEST_CASE("the inversion's curves: total and the enabled terms weighted, stages separated") {
  const std::vector<inversion::StageLog> stages = {stage({8, 4}), stage({2, 1, 0.5}), stage({1})};
  loss::LossOptions weights;
  weights.l1_texture.enabled = true;
  const double mask = weights.chamfer_mask.weight, pixel = weights.chamfer_texture_pixel.weight,
               latent = weights.latent.weight, l1 = weights.l1_texture.weight;
  std::vector<CurveSeries> expected = {
      {"total", "#000000", {}},         {"mask ×" + std::to_string(int(mask)), "#d62728", {}},
      {"pixel texture", "#1f77b4", {}}, {"latent", "#2ca02c", {}},
      {"L1 texture", "#17becf", {}},  // smoothness and the other baselines are off
  };
  const std::vector<double> totals = {8, 4, 2, 1, 0.5, 1};
  for (size_t i = 0; i < totals.size(); ++i) {
    const double x = double(i), t = totals[i];
    expected[0].points.emplace_back(x, t);
    expected[1].points.emplace_back(x, mask * (t / 10));
    expected[2].points.emplace_back(x, pixel * (t / 20));
    expected[3].points.emplace_back(x, latent * (t / 40));
    expected[4].points.emplace_back(x, l1 * (t / 80));
  }
  CHECK(loss_curves_svg(stages, weights) ==
        curves_svg(expected, {1.5, 4.5}, "iteration (3 stages)", true));
}

TEST_CASE("one stage has no separator; switched-off terms have no curve") {
  loss::LossOptions weights;
  weights.chamfer_texture_pixel.enabled = false;
  weights.latent.enabled = false;
  const std::string svg = loss_curves_svg({stage({3, 2, 1})}, weights);
  CHECK(svg.find("stroke-dasharray") == std::string::npos);
  CHECK(svg.find(">pixel texture</text>") == std::string::npos);
  CHECK(svg.find(">latent</text>") == std::string::npos);
  CHECK(svg.find(">total</text>") != std::string::npos);
  CHECK(svg.find(">iteration (1 stages)</text>") != std::string::npos);
}
