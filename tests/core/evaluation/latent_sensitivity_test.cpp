#include "core/evaluation/latent_sensitivity.h"

#include <doctest/doctest.h>

#include <cmath>

#include "core/evaluation/log_log_plot.h"
#include "geometry/error.h"
#include "tests/core/inversion/small_generator.h"

using namespace meshinv;
using namespace meshinv::evaluation;

TEST_CASE("log-log fit recovers a power law and counts what it drops") {
  std::vector<double> x, y;
  for (double v = 1e-6; v < 1; v *= 3) x.push_back(v), y.push_back(3 * v * v);
  x.push_back(1), y.push_back(0);  // not on a log axis
  const LossFit fit = fit_log_log("test", x, y);
  CHECK(fit.slope == doctest::Approx(2.0));
  CHECK(fit.intercept == doctest::Approx(std::log10(3.0)));
  CHECK(fit.r_squared == doctest::Approx(1.0));
  CHECK(fit.dropped == 1);
  const std::vector<double> etas = log_spaced(1e-6, 1e-1, 11);
  CHECK(etas.front() == doctest::Approx(1e-6));
  CHECK(etas[2] == doctest::Approx(1e-5));
  CHECK(etas.back() == doctest::Approx(1e-1));
  CHECK_THROWS_AS(log_spaced(0, 1, 3), Error);
}

TEST_CASE("sensitivity study on a small random generator: errors grow with the jitter") {
  auto generator = test::small_inversion_generator(11);
  SensitivityOptions options;
  options.samples = 2;
  options.etas = {1e-3, 1e-2, 1e-1};
  options.size = 64;
  options.surface_samples = 500;
  const SensitivityStudy study = run_sensitivity_study(*generator, options);
  REQUIRE(study.points.size() == 6);
  for (int s = 0; s < 2; ++s) {
    const SensitivityPoint& small = study.points[size_t(3 * s)];
    const SensitivityPoint& large = study.points[size_t(3 * s + 2)];
    CHECK(small.sample == s);
    CHECK(large.chamfer_3d > small.chamfer_3d);
    CHECK(std::abs(large.chamfer_mask) > std::abs(small.chamfer_mask));
    CHECK(large.hard_iou >= small.hard_iou);
    CHECK(sensitivity_loss(large, 0) == std::abs(large.chamfer_mask));
    CHECK(large.chamfer_3d > 0);
  }
  REQUIRE(study.fits.size() == 5);
  CHECK(study.fits[0].loss == "chamfer_mask");
  CHECK(study.fits[0].slope > 0);

  std::vector<ScatterSeries> series = {{"chamfer mask", "#1f77b4", {}, std::nullopt}};
  for (const SensitivityPoint& p : study.points) {
    series[0].points.emplace_back(p.chamfer_3d, sensitivity_loss(p, 0));
  }
  series[0].line = std::make_pair(study.fits[0].slope, study.fits[0].intercept);
  const Image plot = log_log_panels_image(series, 100);
  CHECK(plot.width == 100);
  bool blue = false;
  for (int y = 0; y < plot.height; ++y) {
    for (int x = 0; x < plot.width; ++x) {
      blue = blue || (plot.at(x, y, 2) > 0.7f && plot.at(x, y, 0) < 0.2f);
    }
  }
  CHECK(blue);
  const std::string svg = log_log_panels_svg(series, "3D Chamfer");
  CHECK(svg.find("<circle") != std::string::npos);
  CHECK(svg.find("slope") != std::string::npos);
}
