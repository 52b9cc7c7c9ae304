#pragma once
// The frame the written mesh (mesh.obj, mesh.ply) is in, `reconstruct --frame` (issue 19):
// - upright (the default): y up, as MeshLab, Blender's OBJ import and glTF expect, and the front
//   towards +z (glTF's "front faces +Z"); x then follows for a right-handed frame. Up and front
//   are the model's (prior::ModelAxes, in its file's metadata; cars: up +z, front +y, so the
//   rotation is (x, y, z) → (−x, z, y));
// - photo: the solved camera's own frame: the mesh rotated by the camera's rotation and turned to
//   NDC axes (x right, y up, z towards the viewer), neither scaled nor moved, so the default
//   MeshLab view (looking down −z, y up) shows it as the photo does;
// - canonical: the model's canonical frame itself (cars: up +z; MeshLab opens it looking down on
//   the roof).
// camera.json is written for the mesh in that frame: the camera q ⊗ r̄ (r: the frame's rotation)
// maps the written mesh onto the crop exactly as the solved camera maps the canonical one. With
// the raw quaternion (--quaternion raw), whose qrot also scales by |q|², that holds to |q|² − 1.
#include <Eigen/Geometry>
#include <string>

#include "core/prior/model_axes.h"
#include "geometry/camera.h"
#include "geometry/mesh.h"

namespace meshinv::reconstruction {

enum class OutputFrame { upright, photo, canonical };

const char* output_frame_name(OutputFrame frame);
// "upright", "photo" or "canonical". Throws meshinv::Error "must be upright, photo or canonical,
// got "…"" for another word (callers prefix the option's name).
OutputFrame parse_output_frame(const std::string& name);

// The rotation from the model's canonical frame to `frame`. `camera`: the solved camera (photo
// frame: its normalised rotation).
Eigen::Quaternionf output_frame_rotation(OutputFrame frame, const prior::ModelAxes& axes,
                                         const WeakPerspectiveCamera<float>& camera);

// `camera` for the mesh rotated by `rotation`: quaternion q ⊗ r̄ (|q| kept), scale and
// translation unchanged.
WeakPerspectiveCamera<float> camera_in_output_frame(const WeakPerspectiveCamera<float>& camera,
                                                    const Eigen::Quaternionf& rotation);

// Rotates every vertex of `mesh` by `rotation`; normals updated, UVs untouched.
void rotate_mesh(Mesh& mesh, const Eigen::Quaternionf& rotation);

}  // namespace meshinv::reconstruction
