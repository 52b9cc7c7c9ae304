#include "geometry/postprocess/postprocess_file.h"

#include <fstream>

#include "geometry/atomic_output.h"
#include "geometry/error.h"
#include "geometry/image_io.h"
#include "geometry/mesh_io.h"
#include "geometry/mesh_texture_path.h"

namespace meshinv::postprocess {
namespace {

PostprocessReport checked_postprocess(MeshFile& file, const std::string& path,
                                      const PostprocessOptions& options) {
  PostprocessReport report;
  try {
    report = postprocess(file.mesh, options);
  } catch (const Error& error) {
    throw file_error(path, error.what());
  }
  const int not_kept = file.degenerate_triangles + file.non_manifold_triangles;
  report.input_file = InputFileFaces{file.file_triangles, not_kept};
  if (file.non_manifold_triangles > 0) report.input.two_manifold = false;
  if (not_kept > 0)
    report.warnings.insert(report.warnings.begin(), dropped_faces_warning(file, path));
  return report;
}

}  // namespace

PostprocessReport postprocess_file(const PostprocessFiles& files,
                                   const PostprocessOptions& options) {
  MeshFile file = read_mesh(files.input);
  if (!file.has_wedge_uvs) throw file_error(files.input, "has no texture coordinates (wedge UVs)");
  const Image texture = read_image(mesh_texture_path(file, files.input, files.texture));
  const PostprocessReport report = checked_postprocess(file, files.input, options);

  StagedOutput report_output;
  if (files.report) {
    const std::string temporary = report_output.stage(*files.report);
    std::ofstream out(temporary);
    out << postprocess_report_json(report, options) << "\n";
    out.close();  // the last flush is where a full disk shows
    if (!out) throw file_error(*files.report, "cannot write");
  }
  write_textured_mesh(files.output, file.mesh, texture);
  report_output.commit();
  return report;
}

}  // namespace meshinv::postprocess
