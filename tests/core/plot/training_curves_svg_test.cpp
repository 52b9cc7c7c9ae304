#include "core/plot/training_curves_svg.h"

#include <doctest/doctest.h>

#include "core/plot/curves_svg.h"

using namespace meshinv::plot;

namespace {

// `steps` values of one kind at every other iteration from `first`, value(k) for the k-th step.
template <class Value>
IterationValues steps_of_a_kind(int first, int steps, Value value) {
  IterationValues values;
  for (int k = 0; k < steps; ++k) values.emplace_back(double(first + 2 * k), value(k));
  return values;
}

}  // namespace

TEST_CASE("training curves plot the means of each window of steps at the window's last step") {
  // 60 discriminator steps (even iterations) and 60 generator steps (odd ones), window 25: two
  // whole windows each; the last 10 steps make no point.
  TrainingLosses losses;
  losses.uv_real = steps_of_a_kind(0, 60, [](int k) { return k < 25 ? 1.0 : 3.0; });
  losses.uv_fake = steps_of_a_kind(0, 60, [](int k) { return double(k); });
  losses.patch_real = steps_of_a_kind(0, 60, [](int) { return 0.5; });
  losses.patch_fake = steps_of_a_kind(0, 60, [](int k) { return k % 2 ? 0.0 : 2.0; });
  losses.generator_uv = steps_of_a_kind(1, 60, [](int) { return -1.0; });
  losses.generator_patch = steps_of_a_kind(1, 60, [](int k) { return k >= 50 ? 100.0 : 2.0; });

  const std::vector<CurveSeries> means = {
      {"UV D real", "#1f77b4", {{48, 1}, {98, 3}}},
      {"UV D fake", "#ff7f0e", {{48, 12}, {98, 37}}},  // means of 0..24 and 25..49
      {"patch D real", "#2ca02c", {{48, 0.5}, {98, 0.5}}},
      {"patch D fake", "#d62728", {{48, 26.0 / 25}, {98, 24.0 / 25}}},
      {"G uv", "#9467bd", {{49, -1}, {99, -1}}},
      {"G patch", "#8c564b", {{49, 2}, {99, 2}}},  // the 100s come after the second window
  };
  CHECK(training_curves_svg(losses) ==
        curves_svg(means, {}, "iteration (means over 25 steps of a kind)", false));
}

TEST_CASE("the window is the caller's and named on the x axis") {
  TrainingLosses losses;
  losses.generator_uv = steps_of_a_kind(1, 6, [](int k) { return double(k); });
  const std::string svg = training_curves_svg(losses, 3);
  CHECK(svg.find(">iteration (means over 3 steps of a kind)</text>") != std::string::npos);
  CHECK(svg == curves_svg({{"UV D real", "#1f77b4", {}},
                           {"UV D fake", "#ff7f0e", {}},
                           {"patch D real", "#2ca02c", {}},
                           {"patch D fake", "#d62728", {}},
                           {"G uv", "#9467bd", {{5, 1}, {11, 4}}},
                           {"G patch", "#8c564b", {}}},
                          {}, "iteration (means over 3 steps of a kind)", false));
}
