#pragma once
// Cameras as JSON files, in the reference's 7-vector convention (method-reference §3):
//   {"scale": 0.7, "translation": [tx, ty], "rotation": [qw, qx, qy, qz]}
// (MeshInversion's names), or {"camera": [s, tx, ty, qw, qx, qy, qz]}. A "translation" with a
// third (z) value is accepted and ignored, as the reference ignores it.
#include <string>

#include "geometry/camera.h"

namespace meshinv {

// Throws meshinv::Error naming `path` if it is missing or not a file, not JSON, or lacks or
// mistypes a field, and naming the field for a value no camera has: a non-finite one, a scale
// outside [1e-4, 1e4], a translation outside [-1e4, 1e4], a quaternion of length outside
// [1e-4, 1e4] (zero among them).
WeakPerspectiveCamera<float> read_camera_json(const std::string& path);

// Writes the first form, atomically.
void write_camera_json(const std::string& path, const WeakPerspectiveCamera<float>& camera);

}  // namespace meshinv
