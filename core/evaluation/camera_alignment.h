#pragma once
// The known-camera alignment of a reconstruction with its ground truth. A dataset camera C_gt maps
// the asset's canonical frame (unit half-length, docs/datasets.md) onto the photo; the inversion
// ends with its own camera C_rec for its object space. Both are weak-perspective similarities
// (method-reference §3) with no depth translation, so the reconstruction in the canonical frame is
//   X_canonical = C_gt⁻¹(C_rec(X)) = R_gtᵀ·(qrot(q_rec, s_rec·X) + t_rec − t_gt) / s_gt,
// t = (tx, ty, 0): the reconstruction is placed where its own camera puts it in the picture and
// read back through the true camera. When the inversion keeps the true camera, this is the
// identity; it also corrects a fine-tuned or estimated camera. The one thing a weak-perspective
// picture cannot tell, depth, is fixed by both cameras putting their object origin at depth 0.
#include "core/inversion/prepare_photo.h"
#include "geometry/camera.h"
#include "geometry/mesh_arrays.h"

namespace meshinv::evaluation {

// `vertices` (#V by 3, the reconstruction's object space) in the reference camera's object frame.
// `reconstruction_mode`: how the inversion applied its quaternion; the reference camera's
// quaternion is normalised. Throws meshinv::Error for a reference scale of 0 or a zero quaternion.
MatrixX3fR align_by_cameras(const MatrixX3fR& vertices,
                            const WeakPerspectiveCamera<float>& reconstruction_camera,
                            QuaternionMode reconstruction_mode,
                            const WeakPerspectiveCamera<float>& reference_camera);

// The crop camera as a camera of the whole photo: one function, beside camera_in_crop.
using inversion::camera_in_photo;

}  // namespace meshinv::evaluation
