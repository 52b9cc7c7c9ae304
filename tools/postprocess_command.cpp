// meshinv postprocess: weld, check and optionally subdivide a textured mesh, keeping its texture.
#include <filesystem>
#include <fstream>
#include <iostream>

#include "geometry/atomic_output.h"
#include "geometry/error.h"
#include "geometry/mesh_io.h"
#include "geometry/postprocess/postprocess.h"
#include "tools/arguments.h"
#include "tools/commands.h"

namespace meshinv::cli {
namespace {

namespace fs = std::filesystem;

const std::vector<OptionSpec> kOptions = {
    {"output", true, "output mesh: out.obj (+ .mtl + .png) or out.ply (+ .png)"},
    {"subdivide", true, "subdivision levels (default 0)"},
    {"scheme", true, "subdivision scheme: loop (default, x4 faces per level) or sqrt3 (x3)"},
    {"no-weld", false, "keep vertices as they are (default: weld coincident ones and orient)"},
    {"texture", true, "texture image (default: the one the mesh file names)"},
    {"report", true, "also write the checks and what was changed as JSON to this file"},
    {"help", false, "show this help"},
};

constexpr char kUsage[] =
    "usage: meshinv postprocess IN.obj|IN.ply -o OUT.obj|OUT.ply [--subdivide N] "
    "[--scheme loop|sqrt3] [--report r.json]\n";

std::string texture_path(const Arguments& args, const MeshFile& file, const std::string& path) {
  if (args.has("texture")) return *args.get("texture");
  if (file.texture_file.empty()) {
    throw file_error(path, "names no texture; give one with --texture");
  }
  return (fs::path(path).parent_path() / file.texture_file).string();
}

void print_checks(const postprocess::PostprocessReport& report) {
  const postprocess::MeshChecks& c = report.output;
  const auto yes_no = [](bool b) { return b ? "yes" : "no"; };
  std::cout << c.vertices << " vertices, " << c.faces << " faces, " << c.components
            << " components, Euler characteristic " << c.euler_characteristic << "\n"
            << "closed: " << yes_no(c.closed) << ", 2-manifold: " << yes_no(c.two_manifold)
            << ", outward oriented: " << yes_no(c.outward_oriented)
            << ", self-intersections: " << c.self_intersections
            << ", degenerate faces: " << c.degenerate_faces << "\n"
            << "welded: " << report.weld.merged_vertices << " vertices merged, "
            << report.weld.collapsed_faces << " faces collapsed, " << report.weld.reversed_faces
            << " faces reversed, " << report.weld.split_vertices << " vertices split\n";
  for (const std::string& warning : report.warnings) {
    std::cerr << "meshinv postprocess: warning: " << warning << "\n";
  }
}

// The postprocess of a mesh read from `path`: its problems name the file, and the report tells
// the file's faces from those kept (a face OpenMesh refuses makes the input no 2-manifold).
postprocess::PostprocessReport checked_postprocess(MeshFile& file, const std::string& path,
                                                   const postprocess::PostprocessOptions& options) {
  postprocess::PostprocessReport report;
  try {
    report = postprocess::postprocess(file.mesh, options);
  } catch (const Error& error) {
    throw file_error(path, error.what());
  }
  const int not_kept = file.degenerate_triangles + file.non_manifold_triangles;
  report.input_file = postprocess::InputFileFaces{file.file_triangles, not_kept};
  if (file.non_manifold_triangles > 0) report.input.two_manifold = false;
  if (not_kept > 0)
    report.warnings.insert(report.warnings.begin(), dropped_faces_warning(file, path));
  return report;
}

}  // namespace

int run_postprocess_command(int argc, char** argv) {
  const Arguments args(argc, argv, 2, kOptions);
  if (args.has("help")) {
    std::cout << kUsage << usage_lines(kOptions);
    return 0;
  }
  if (args.positionals().size() != 1)
    throw Error(std::string("expected one input mesh\n") + kUsage);
  const std::string input = args.positionals()[0];
  const std::string output = args.require("output");
  postprocess::PostprocessOptions options;
  options.weld = !args.has("no-weld");
  options.subdivision_levels = args.get_int("subdivide", 0);
  if (options.subdivision_levels < 0 ||
      options.subdivision_levels > postprocess::kMaxSubdivisionLevels) {
    throw Error("option --subdivide must be in [0, " +
                std::to_string(postprocess::kMaxSubdivisionLevels) + "], got " +
                std::to_string(options.subdivision_levels));
  }
  if (args.has("scheme"))
    options.scheme = postprocess::parse_subdivision_scheme(*args.get("scheme"));

  MeshFile file = read_mesh(input);
  if (!file.has_wedge_uvs) throw file_error(input, "has no texture coordinates (wedge UVs)");
  const Image texture = read_image(texture_path(args, file, input));
  const postprocess::PostprocessReport report = checked_postprocess(file, input, options);

  // The report is staged first so that an unwritable report path fails before the mesh appears.
  StagedOutput report_output;
  if (args.has("report")) {
    const std::string report_path = *args.get("report");
    const std::string temporary = report_output.stage(report_path);
    std::ofstream out(temporary);
    out << postprocess::postprocess_report_json(report, options) << "\n";
    out.close();  // the last flush is where a full disk shows
    if (!out) throw file_error(report_path, "cannot write");
  }
  write_textured_mesh(output, file.mesh, texture);
  report_output.commit();
  std::cout << "wrote " << output << "\n";
  print_checks(report);
  return 0;
}

}  // namespace meshinv::cli
