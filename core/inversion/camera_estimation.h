#pragma once
// A camera from the silhouette alone (the reference takes CMR's predicted camera instead,
// method-reference §3): for every rotation hypothesis (azimuths about the evaluation turntable's
// canonical pose, §8, times elevations about x) the scale and translation that fit the projected
// mean shape's bounding box to the mask's (times a few scale factors), scored by the Chamfer mask
// loss (§5.1); the best is then refined by Adam on the camera alone with that loss.
#include "core/inversion/inversion_options.h"
#include "core/loss/chamfer_mask.h"
#include "geometry/camera.h"
#include "geometry/mesh_arrays.h"

namespace meshinv::inversion {

struct CameraEstimate {
  WeakPerspectiveCamera<float> camera;
  double search_loss = 0;   // mask loss of the best hypothesis
  double refined_loss = 0;  // after refinement
  int hypotheses = 0;
};

// `shape`: #V by 3 vertices (the generator's mean shape, z = 0); `mask_loss`: built on the target
// mask. Throws meshinv::Error for invalid search options.
CameraEstimate estimate_camera(const MatrixX3fR& shape, loss::ChamferMask& mask_loss,
                               const CameraSearchOptions& options, QuaternionMode mode);

}  // namespace meshinv::inversion
