#pragma once
// The canonical frame of a category's assets (docs/datasets.md), the one the evaluation
// turntable's canonical pose R0 = Rz(60°)·Ry(−90°) (method-reference §8) looks at side-on:
// - bilateral symmetry plane x = 0 (left/right = ±x, as the template's symmetry, §1.3);
// - up = +z: the turntable spins about the object axis R0ᵀ·(0, 1, 0) = (0, 0.5, −0.866), 30°
//   from −z, and the camera search of the inversion spins about it as well; with up = +y a car
//   would show upside down at 120° in every such view;
// - front = +y: at the canonical pose the front points to the left of the picture;
// - centred at the bounding-box centre, scaled so the largest half-extent is 1, the template
//   sphere's radius (§1.2): an asset and a generated mesh span the same box.
#include <Eigen/Core>
#include <string>

#include "geometry/mesh.h"

namespace meshinv {

inline constexpr float kCanonicalHalfExtent = 1.0f;  // the template sphere's radius (§1.2)

// Rotation (orthonormal, det +1) from a file's axes to the canonical ones, written as the file
// axis that becomes canonical x, y and z: "x,-z,y" maps file x → x, file −z → y, file y → z.
// Throws meshinv::Error naming the text if it is not a signed permutation of x, y, z with
// determinant +1.
Eigen::Matrix3f parse_axis_mapping(const std::string& text);

struct CanonicalPlacement {
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();  // applied first
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();        // bounding-box centre, after rotation
  float scale = 1;                                         // then applied: (R·p − centre)·scale
};

// Rotates `mesh` by `rotation`, centres its bounding box at the origin and scales its largest
// half-extent to kCanonicalHalfExtent; normals updated. Throws meshinv::Error if it is flat in
// every direction (zero extent) or has non-finite points.
CanonicalPlacement canonicalise(Mesh& mesh, const Eigen::Matrix3f& rotation);

struct SymmetryError {
  float mean = 0, max = 0;  // in canonical units (half-extent 1)
};

// Distances from the vertices mirrored at x = 0 to the mesh's surface (nearest point on any
// face): 0 for an exactly mirror-symmetric surface. At most `max_vertices` vertices, evenly
// strided, are measured (brute force over the faces).
SymmetryError mirror_symmetry_error(const Mesh& mesh, int max_vertices = 2000);

}  // namespace meshinv
