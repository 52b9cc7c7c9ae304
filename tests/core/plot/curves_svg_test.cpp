#include "core/plot/curves_svg.h"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <sstream>

using namespace meshinv::plot;

namespace {

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The (x, y) pairs of the `index`-th polyline.
std::vector<std::pair<double, double>> polyline(const std::string& svg, size_t index) {
  size_t at = 0;
  for (size_t k = 0; k <= index; ++k) at = svg.find("<polyline", at + 1);
  REQUIRE(at != std::string::npos);
  const size_t begin = svg.find("points=\"", at) + 8, end = svg.find('"', begin);
  std::istringstream points(svg.substr(begin, end - begin));
  std::vector<std::pair<double, double>> xy;
  double x, y;
  char comma;
  while (points >> x >> comma >> y) xy.emplace_back(x, y);
  return xy;
}

}  // namespace

TEST_CASE("curves_svg draws one polyline and one legend entry per series") {
  const std::vector<CurveSeries> series = {{"first", "#123456", {{0, 1}, {1, 2}, {2, 3}}},
                                           {"second", "#abcdef", {{0, 3}, {2, 1}}}};
  const std::string svg = curves_svg(series, {}, "iteration", false);
  CHECK(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0) == 0);
  CHECK(svg.size() - svg.rfind("</svg>\n") == 7);
  CHECK(count(svg, "<polyline") == 2);
  CHECK(count(svg, ">first</text>") == 1);
  CHECK(count(svg, ">second</text>") == 1);
  CHECK(count(svg, "stroke=\"#abcdef\"") == 2);  // its curve and its legend line
  CHECK(count(svg, ">iteration</text>") == 1);
  CHECK(polyline(svg, 0).size() == 3);
  CHECK(polyline(svg, 1).size() == 2);
}

TEST_CASE("curves_svg spans the x range over the plot area and puts larger values higher") {
  const std::string svg =
      curves_svg({{"a", "#000000", {{10, 1}, {20, 4}, {30, 2}}}}, {}, "x", false);
  const auto xy = polyline(svg, 0);
  REQUIRE(xy.size() == 3);
  CHECK(xy[0].first == doctest::Approx(70));   // the left margin
  CHECK(xy[2].first == doctest::Approx(570));  // the width less the legend's margin
  CHECK(xy[1].first == doctest::Approx(320));
  CHECK(xy[1].second < xy[2].second);  // 4 above 2
  CHECK(xy[2].second < xy[0].second);  // 2 above 1
}

TEST_CASE("on a log scale values that are not positive are skipped; on a linear one only NaN") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<CurveSeries> series = {
      {"a", "#000000", {{0, 1}, {1, 0}, {2, -1}, {3, nan}, {4, 100}}}};
  const std::string log_svg = curves_svg(series, {}, "x", true);
  CHECK(polyline(log_svg, 0).size() == 2);
  CHECK(count(log_svg, ">1e0</text>") == 1);  // decade labels from 1 to 100
  CHECK(count(log_svg, ">1e2</text>") == 1);
  CHECK(count(log_svg, ">1e-1</text>") == 0);
  CHECK(polyline(curves_svg(series, {}, "x", false), 0).size() == 4);
}

TEST_CASE("separators are dashed vertical lines at their x") {
  const std::string svg =
      curves_svg({{"a", "#000000", {{0, 1}, {4, 2}}}}, {1, 3}, "iteration", true);
  CHECK(count(svg, "stroke-dasharray") == 2);
  CHECK(count(svg, "<line x1=\"195.00\" x2=\"195.00\"") == 1);  // 70 + 500 · 1/4
  CHECK(count(svg, "<line x1=\"445.00\" x2=\"445.00\"") == 1);  // 70 + 500 · 3/4
}

TEST_CASE("a plot without usable values is still a complete picture with an axis") {
  for (const bool log_scale : {false, true}) {
    const std::string svg = curves_svg({{"empty", "#000000", {{0, -1}}}}, {}, "x", log_scale);
    CHECK(svg.find("</svg>") != std::string::npos);
    CHECK(count(svg, "text-anchor=\"end\"") >= 2);  // at least two axis labels
    CHECK(svg.find("nan") == std::string::npos);
    CHECK(svg.find("inf") == std::string::npos);
  }
}
