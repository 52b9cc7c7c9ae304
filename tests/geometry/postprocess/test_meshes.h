#pragma once
// Meshes the post-processing tests run over: the template, a deformed template, a soup with every
// vertex split per face (as STL or some exporters write), a self-intersecting template, the
// chicken.
#include <string>

#include "geometry/mesh.h"

namespace meshinv::test {

// Mesh-map noise small enough that the deformed template does not fold (0.1 folds the small pole
// faces: 27 to 312 intersecting face pairs seen).
inline constexpr float kUnfoldedAmplitude = 0.01f;

// The template decoded through MeshMapDecoder from a random full mesh map of values uniform in
// [−amplitude, amplitude] (seeded).
Mesh deformed_template(int rings, unsigned seed, float amplitude);

// The same triangles and corner UVs with three fresh vertices per face (nothing shared).
Mesh split_every_vertex(const Mesh& mesh);

// The 16-ring template with its north pole pulled through the sphere to y = −1.5: the pole's fan
// crosses the southern faces.
Mesh template_with_pole_pushed_through();

// A copy of `mesh` with every face reversed (corner UVs moved with their corners).
Mesh reversed(const Mesh& mesh);

// The CC0 chicken (tests/data/real/chicken), read through mesh_io.
Mesh chicken();

}  // namespace meshinv::test
