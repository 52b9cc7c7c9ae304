#pragma once
// The one call that turns a mesh out of the inversion (or any textured triangle mesh) into an
// editable one: seams welded into a closed, outward oriented 2-manifold, optional subdivision
// with wedge UVs, and the checks a user wants reported (self-intersections, closedness,
// orientation, components, degenerate faces).
//
//   meshinv::postprocess::PostprocessOptions options;      // defaults: weld, no subdivision
//   options.subdivision_levels = 1;
//   const auto report = meshinv::postprocess::postprocess(mesh, options);
//   for (const std::string& w : report.warnings) std::cerr << "warning: " << w << "\n";
//
// Link meshinv::postprocess (it brings CGAL).
#include <optional>
#include <string>
#include <vector>

#include "geometry/mesh.h"
#include "geometry/postprocess/mesh_checks.h"
#include "geometry/postprocess/subdivide.h"
#include "geometry/postprocess/weld_seams.h"

namespace meshinv::postprocess {

struct PostprocessOptions {
  bool weld = true;  // merge coincident vertices and orient (weld_seams.h)
  // Weld distance as a fraction of the bounding-box diagonal: far below any edge of a 32-segment
  // template (~0.1 of a unit sphere's diagonal 3.5) and above float noise of a re-read file.
  double weld_tolerance = 1e-6;
  int subdivision_levels = 0;  // 0: none; each Loop level ×4 faces, each √3 level ×3
  SubdivisionScheme scheme = SubdivisionScheme::loop;
};

// What the input file listed, when the mesh came from one (read_mesh's counts): its triangles and
// those the mesh could not keep, so that a report does not describe a silently pruned mesh.
struct InputFileFaces {
  int triangles = 0;
  int not_kept = 0;
};

struct PostprocessReport {
  std::optional<InputFileFaces> input_file;  // set by the caller that read the file
  MeshChecks input;                          // before anything changed (of the faces kept)
  WeldReport weld;                           // all zero when options.weld is false
  MeshChecks output;                         // of the mesh as returned
  // One sentence per problem left in the output (not closed, not a 2-manifold, inward, self-
  // intersecting, degenerate faces, vertices split by welding); empty for a clean mesh.
  std::vector<std::string> warnings;
};

// Welds (if asked), subdivides `options.subdivision_levels` times and checks `mesh`, in place.
// Wedge UVs are kept per corner throughout, so the mesh keeps its texture.
// Throws meshinv::Error for options out of range (negative tolerance, levels outside
// [0, kMaxSubdivisionLevels]) or a mesh without faces (also after welding). On a throw the mesh
// may have been welded already.
PostprocessReport postprocess(Mesh& mesh, const PostprocessOptions& options);

// The report (and the options that produced it) as a JSON object, for report files.
std::string postprocess_report_json(const PostprocessReport& report,
                                    const PostprocessOptions& options);

}  // namespace meshinv::postprocess
