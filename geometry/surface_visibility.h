#pragma once
// Whether points on a mesh are the first surface a weak-perspective camera sees along their rays.
// A weak-perspective camera is orthographic in NDC (method-reference §3: larger NDC z is nearer
// the viewer), so the scene holds the mesh's NDC positions and every ray runs along −z from in
// front of the mesh's bounds; a point is visible when nothing is hit before it, up to a tolerance
// (the point's own face and faces that meet it at a crease would otherwise hide it by rounding).
#include <vector>

#include "geometry/embree_scene.h"
#include "geometry/mesh_arrays.h"

namespace meshinv {

// Default tolerance, as a fraction of the diagonal of the mesh's NDC bounds: far below a texel of
// a 512² texture on a mesh that fills the image, far above float rounding.
constexpr float kVisibilityRelativeTolerance = 1e-3f;

// `relative` × the diagonal of `ndc_scene`'s bounds.
float visibility_tolerance(const EmbreeScene& ndc_scene,
                           float relative = kVisibilityRelativeTolerance);

// For each of `ndc_points` (#P by 3, NDC positions of points on the mesh of `ndc_scene`): 1 if
// no face of the scene lies in front of it by more than `tolerance` (NDC units) along −z, else 0.
// Coherent 16-ray packets (rtcOccluded16); pass points in surface order for coherence.
std::vector<unsigned char> unoccluded_in_ndc(const EmbreeScene& ndc_scene,
                                             const MatrixX3fR& ndc_points, float tolerance);

}  // namespace meshinv
