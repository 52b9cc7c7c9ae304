#pragma once
// Where the output mesh's self-intersections went (issue 19), for report.json: how many face
// pairs the latent stages' shape had, how many the shape refinement left, how many mirror pairs
// of vertices were put back on their side of the mirror plane (geometry/mirror_fold.h) and how
// many pairs the written mesh still has.
#include <optional>
#include <string>

#include "core/inversion/inverter.h"
#include "geometry/mesh.h"
#include "geometry/postprocess/postprocess.h"

namespace meshinv::reconstruction {

struct SelfIntersectionRecord {
  std::optional<int> before_refinement;  // of the latent stages' shape; set when it was refined
  int decoded = 0;                       // of the final shape as decoded, before the unfolding
  int unfolded_mirror_pairs = 0;
  int remaining = 0;  // in the written mesh (post-processed)

  // "none found", "removed by refinement", "repaired" or "remaining N".
  std::string status() const;
};

// Counts them (CGAL, a box intersection per shape: milliseconds) on `template_mesh` with the
// result's shapes; `written`: the post-processing report of the mesh as written.
SelfIntersectionRecord self_intersection_record(const Mesh& template_mesh,
                                                const inversion::InversionResult& result,
                                                const postprocess::PostprocessReport& written);

}  // namespace meshinv::reconstruction
