// postprocess_report_json (declared in postprocess.h): nlohmann::json stays in this file.
#include <nlohmann/json.hpp>

#include "geometry/postprocess/postprocess.h"

namespace meshinv::postprocess {
namespace {

nlohmann::json checks_json(const MeshChecks& c) {
  return {{"vertices", c.vertices},
          {"faces", c.faces},
          {"closed", c.closed},
          {"boundary_edges", c.boundary_edges},
          {"two_manifold", c.two_manifold},
          {"non_manifold_vertices", c.non_manifold_vertices},
          {"isolated_vertices", c.isolated_vertices},
          {"outward_oriented", c.outward_oriented},
          {"inward_components", c.inward_components},
          {"volume", c.volume},
          {"components", c.components},
          {"euler_characteristic", c.euler_characteristic},
          {"degenerate_faces", c.degenerate_faces},
          {"self_intersecting", c.self_intersecting},
          {"self_intersections", c.self_intersections}};
}

}  // namespace

std::string postprocess_report_json(const PostprocessReport& report,
                                    const PostprocessOptions& options) {
  nlohmann::json json = {{"options",
                          {{"weld", options.weld},
                           {"weld_tolerance", options.weld_tolerance},
                           {"subdivision_levels", options.subdivision_levels},
                           {"scheme", to_string(options.scheme)}}},
                         {"input", checks_json(report.input)},
                         {"weld",
                          {{"merged_vertices", report.weld.merged_vertices},
                           {"collapsed_faces", report.weld.collapsed_faces},
                           {"reversed_faces", report.weld.reversed_faces},
                           {"split_vertices", report.weld.split_vertices}}},
                         {"output", checks_json(report.output)},
                         {"warnings", report.warnings}};
  if (report.input_file) {
    json["input_file"] = {{"triangles", report.input_file->triangles},
                          {"not_kept", report.input_file->not_kept}};
  }
  return json.dump(2);
}

}  // namespace meshinv::postprocess
