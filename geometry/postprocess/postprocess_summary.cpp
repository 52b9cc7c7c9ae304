#include "geometry/postprocess/postprocess_summary.h"

#include <sstream>

namespace meshinv::postprocess {

std::string postprocess_summary(const PostprocessReport& report) {
  const MeshChecks& c = report.output;
  const auto yes_no = [](bool b) { return b ? "yes" : "no"; };
  std::ostringstream text;
  text << c.vertices << " vertices, " << c.faces << " faces, " << c.components
       << " components, Euler characteristic " << c.euler_characteristic << "\n"
       << "closed: " << yes_no(c.closed) << ", 2-manifold: " << yes_no(c.two_manifold)
       << ", outward oriented: " << yes_no(c.outward_oriented)
       << ", self-intersections: " << c.self_intersections
       << ", degenerate faces: " << c.degenerate_faces << "\n"
       << "welded: " << report.weld.merged_vertices << " vertices merged, "
       << report.weld.collapsed_faces << " faces collapsed, " << report.weld.reversed_faces
       << " faces reversed, " << report.weld.split_vertices << " vertices split\n";
  return text.str();
}

}  // namespace meshinv::postprocess
