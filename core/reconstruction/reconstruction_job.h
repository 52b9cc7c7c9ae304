#pragma once
// One reconstruction job, the same for every front end (`meshinv reconstruct`, single and
// --batch; `meshinv evaluate`; the MeshLab facade): read the photo and its mask (given, the
// alpha channel or segmented: job_mask.h), pre-process them once (prepare_photo), resolve the
// class (core/prior/class_rule.h), bring a given camera into the crop's frame, run the method
// (the GAN inversion or the no-prior baseline) and write every file of docs/reconstruction.md
// into a staging folder, committed together or not at all.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/reconstruction/reconstruction_files.h"
#include "core/reconstruction/reconstruction_method.h"
#include "core/reconstruction/staging_folder.h"
#include "geometry/camera.h"
#include "geometry/cancellation.h"

namespace meshinv::reconstruction {

// The frame a given camera maps the mesh into: the pre-processed 256² crop (method-reference §3)
// or the whole (square) photo, as `meshinv dataset render` writes it (converted with
// camera_in_crop).
enum class CameraFrame { crop, photo };

// A camera given for the job, read from a JSON file (errors name it) or passed in memory.
struct JobCamera {
  CameraFrame frame = CameraFrame::crop;
  std::string file;  // the camera JSON; empty: `camera` below
  WeakPerspectiveCamera<float> camera;

  static JobCamera from_file(CameraFrame frame, const std::string& path);
  static JobCamera in_memory(CameraFrame frame, const WeakPerspectiveCamera<float>& camera);
};

struct ReconstructionJob {
  std::string photo;                // RGB(A) image file
  // Silhouette image; none: the photo's alpha channel when it is not fully opaque, else segmented
  // by the method's segmenter (job_mask.h).
  std::optional<std::string> mask;
  std::optional<JobCamera> camera;  // none: estimated from the mask
  std::optional<std::int64_t> class_index;
  std::string class_source = "the class";  // where class_index comes from, for errors: "--class"
  std::filesystem::path output;            // the output folder
};

// How a job reports and stops: `progress` gets the method's phases; `cancellation` is polled
// before the work and around each progress report (the methods report outside their parallel
// regions), throwing meshinv::Cancelled.
struct JobControl {
  inversion::ProgressCallback progress;
  Cancellation cancellation;
};

struct JobOutcome {
  inversion::InversionResult result;
  ReconstructionOutput written;
  // The segmentation's warnings (prefixed "mask: "), the method's, then the output mesh's
  // (prefixed "output mesh: "), to show the user.
  std::vector<std::string> warnings;
};

// Runs `job` and commits its output folder. Throws meshinv::Error naming the user's file (photo,
// mask, camera, model) for bad input, or Cancelled; nothing is left in the output folder then.
JobOutcome run_reconstruction_job(ReconstructionMethod& method, const ReconstructionJob& job,
                                  const ReconstructionOutputOptions& output,
                                  const JobControl& control = {});

// The same, writing into the caller's `staging` (its output() replaces job.output) WITHOUT
// committing: for callers that add files of their own and commit the whole folder once.
JobOutcome stage_reconstruction_job(ReconstructionMethod& method, const ReconstructionJob& job,
                                    const ReconstructionOutputOptions& output,
                                    StagingFolder& staging, const JobControl& control = {});

}  // namespace meshinv::reconstruction
