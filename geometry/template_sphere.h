#pragma once
// The ConvMesh template: a UV sphere with poles on ±y and per-corner UVs (method-reference §1.2).
#include "geometry/mesh.h"

namespace meshinv {

// Longitude segments of every ConvMesh template (method-reference §1.2: only segments = 32
// matters).
inline constexpr int kTemplateSegments = 32;

// Builds the unit UV sphere with `rings` latitude bands (16 for CUB, 31 for cars) and `segments`
// longitude segments: 2 + (rings−1)·segments vertices, 2·segments·(rings−1) faces.
// - Vertex (k, j), k = 1..rings−1, j = 0..segments−1, has UV (j/segments, k/rings) and position
//   y = −cos(π v), x = −sin(π v) cos(2π u), z = sin(π v) sin(2π u), so that
//   u = 0.5 − atan2(z, x)/2π and v = 0.5 + asin(y)/π; the seam (u = 0 ≡ 1) is at −x.
// - Seam corners on the u = 1 side carry u = 1; each pole corner has u at its segment's midpoint.
// - Faces are CCW in UV space (v up) and outward in 3D; quads in u ∈ [0.25, 0.75] split along the
//   (u0,v1)–(u1,v0) diagonal and the others along (u0,v0)–(u1,v1) for an even ring count, the
//   other way round for an odd one (as Blender exported the 16- and 31-ring templates), so the
//   triangulation is mirror-symmetric about x = 0.
// Vertex order: south pole, rings from south to north (each from u = 0), north pole.
// Throws meshinv::Error for rings < 2 or segments < 3, or either above kMaxTemplateSide (a
// million vertices at most; the models use 16 or 31 rings of 32 segments).
inline constexpr int kMaxTemplateSide = 1024;
Mesh make_template_sphere(int rings, int segments = kTemplateSegments);

}  // namespace meshinv
