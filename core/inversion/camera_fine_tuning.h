#pragma once
// Whether the inversion fine-tunes its start camera (ours; issue 19). The reference always does
// (method-reference §6): its start camera is CMR's prediction, noisy by construction. Ours starts
// from one of two kinds of camera, and they call for opposite answers (docs/reconstruction.md,
// "Camera fine-tuning", measured on the val pictures):
// - estimated from the mask (camera_estimation.h: a coarse search on the mean shape) — tuning it
//   lowers the 3D Chamfer error, as the reference's tuning of a predicted camera does;
// - given by the user or a dataset — a camera from calibration or a renderer is better than
//   anything the silhouette says: tuning it trades the shape for the pose (the car tilts by
//   15–50° where the prior cannot fit the outline), so it is kept.
// `on` asks for the reference's behaviour with a given camera that is only a guess. This is the
// GAN inversion's rule (and its refinement's); the no-prior baseline tunes any camera unless `off`.
#include <string>

namespace meshinv::inversion {

enum class CameraFineTuning {
  automatic,  // an estimated camera is fine-tuned, a given one is kept
  on,         // always (the reference)
  off,        // never (the paper's fixed-camera ablation, Table 4)
};

// Whether a start camera is fine-tuned under `policy`; `camera_given`: it came from the caller,
// not from the mask.
bool fine_tunes_camera(CameraFineTuning policy, bool camera_given);

// The policy of a front end's two switches: `keep` (--fixed-camera) → off, `fine_tune`
// (--fine-tune-camera) → on, neither → automatic. Throws meshinv::Error for both.
CameraFineTuning camera_fine_tuning_of(bool keep, bool fine_tune);

// "automatic", "on" or "off", as report.json writes it.
const char* camera_fine_tuning_name(CameraFineTuning policy);

}  // namespace meshinv::inversion
