#include "geometry/postprocess/postprocess_summary.h"

#include <doctest/doctest.h>

using namespace meshinv::postprocess;

TEST_CASE("the postprocess summary is three lines: size and topology, checks, weld") {
  PostprocessReport report;
  report.output.vertices = 8;
  report.output.faces = 12;
  report.output.components = 1;
  report.output.euler_characteristic = 2;
  report.output.closed = true;
  report.output.two_manifold = true;
  report.output.outward_oriented = false;
  report.output.self_intersections = 3;
  report.output.degenerate_faces = 1;
  report.weld.merged_vertices = 28;
  report.weld.collapsed_faces = 0;
  report.weld.reversed_faces = 6;
  report.weld.split_vertices = 2;
  report.warnings = {"not part of it"};
  CHECK(postprocess_summary(report) ==
        "8 vertices, 12 faces, 1 components, Euler characteristic 2\n"
        "closed: yes, 2-manifold: yes, outward oriented: no, self-intersections: 3, degenerate "
        "faces: 1\n"
        "welded: 28 vertices merged, 0 faces collapsed, 6 faces reversed, 2 vertices split\n");
}
