#include "core/inversion/camera_fine_tuning.h"

#include "geometry/error.h"

namespace meshinv::inversion {

bool fine_tunes_camera(CameraFineTuning policy, bool camera_given) {
  switch (policy) {
    case CameraFineTuning::on:
      return true;
    case CameraFineTuning::off:
      return false;
    case CameraFineTuning::automatic:
      break;
  }
  return !camera_given;
}

CameraFineTuning camera_fine_tuning_of(bool keep, bool fine_tune) {
  if (keep && fine_tune) {
    throw Error("the camera cannot be both kept fixed and fine-tuned: give one of the two");
  }
  if (keep) return CameraFineTuning::off;
  return fine_tune ? CameraFineTuning::on : CameraFineTuning::automatic;
}

const char* camera_fine_tuning_name(CameraFineTuning policy) {
  switch (policy) {
    case CameraFineTuning::on:
      return "on";
    case CameraFineTuning::off:
      return "off";
    case CameraFineTuning::automatic:
      break;
  }
  return "automatic";
}

}  // namespace meshinv::inversion
