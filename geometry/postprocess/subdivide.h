#pragma once
// Subdivision that keeps the wedge UVs. CGAL's Subdivision_method_3 and OpenMesh's subdividers move
// positions only, so both schemes are written here over OpenMesh (no CGAL needed):
// - positions follow the scheme's masks (Loop 1987 with its original weights; Kobbelt's √3,
//   SIGGRAPH 2000), boundaries as below;
// - UVs are interpolated linearly *inside each old face*, in that face's own corner UVs, so a new
//   vertex on a UV seam gets one UV per side (a new wedge) and a texture lookup at an old vertex
//   is unchanged (its corner UVs are kept bit for bit).
#include <string>

#include "geometry/mesh.h"

namespace meshinv::postprocess {

enum class SubdivisionScheme {
  // Loop: every triangle into 4 (edge midpoints); F → 4F, V → V + E.
  // Edge points 3/8 (a + b) + 1/8 (c + d), old vertices (1 − nβ) v + β Σ neighbours with
  // β = (5/8 − (3/8 + cos(2π/n)/4)²)/n; on a boundary: midpoints and 3/4 v + 1/8 (b₁ + b₂).
  loop,
  // √3: a centroid in every triangle, old edges flipped; F → 3F, V → V + F (two steps: each
  // triangle into 9). Old vertices (1 − α) v + α/n Σ neighbours, α = (4 − 2 cos(2π/n))/9.
  // Edges on a boundary or a UV seam are not flipped (a flipped triangle would straddle two UV
  // charts) and boundary vertices stay in place: a simplification of Kobbelt's boundary rule.
  sqrt3,
};

// "loop" or "sqrt3"; anything else: meshinv::Error listing the valid choices.
SubdivisionScheme parse_subdivision_scheme(const std::string& name);
std::string to_string(SubdivisionScheme scheme);

// Most subdivision levels accepted: 4^8 = 65536 times the faces is already far beyond an editable
// mesh.
inline constexpr int kMaxSubdivisionLevels = 8;

// Applies `levels` steps of `scheme` to the triangle mesh `mesh` (with wedge UVs), in place.
// Old vertices keep their indices (first #V), new ones follow. Normals updated.
// Throws meshinv::Error for levels outside [0, kMaxSubdivisionLevels].
void subdivide(Mesh& mesh, SubdivisionScheme scheme, int levels);

}  // namespace meshinv::postprocess
