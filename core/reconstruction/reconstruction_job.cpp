#include "core/reconstruction/reconstruction_job.h"

#include <algorithm>

#include "core/inversion/phase_profile.h"
#include "core/inversion/prepare_photo.h"
#include "geometry/camera_json.h"
#include "geometry/error.h"
#include "geometry/image_io.h"

namespace meshinv::reconstruction {
namespace {

// The job's input as the method takes it. Errors name the user's files.
struct PreparedJob {
  PhotoAndMask original;  // as read: the photo texture is projected from its full resolution
  MaskOrigin mask_origin;
  inversion::PreparedPhoto photo;
  std::optional<std::int64_t> class_index;
  std::optional<WeakPerspectiveCamera<float>> camera;  // of the crop
  double prepare_seconds = 0, prepare_cpu_seconds = 0;
};

WeakPerspectiveCamera<float> read_job_camera(const JobCamera& camera) {
  return camera.file.empty() ? camera.camera : read_camera_json(camera.file);
}

// Reads and checks everything before the long inversion: photo, mask, camera, class.
PreparedJob prepare_job(ReconstructionMethod& method, const ReconstructionJob& job) {
  PreparedJob prepared;
  JobMask mask = read_job_mask(job.photo, job.mask, method.segmenter());
  prepared.original = std::move(mask.images);
  prepared.mask_origin = std::move(mask.origin);
  const PhotoAndMask& input = prepared.original;
  std::optional<WeakPerspectiveCamera<float>> given;
  if (job.camera) given = read_job_camera(*job.camera);
  const inversion::Stopwatch watch;
  try {
    prepared.photo = inversion::prepare_photo(input.photo, input.mask, method.options().image_size);
  } catch (const Error& error) {
    throw file_error(job.mask.value_or(job.photo), error.what());
  }
  prepared.prepare_seconds = watch.wall();
  prepared.prepare_cpu_seconds = watch.cpu();
  if (job.camera && job.camera->frame == CameraFrame::photo) {
    try {
      given = inversion::camera_in_crop(*given, prepared.photo);
    } catch (const Error& error) {
      if (job.camera->file.empty()) throw;
      throw file_error(job.camera->file, error.what());
    }
  }
  prepared.camera = given;
  prepared.class_index = method.resolve_class(job.class_index, job.class_source);
  return prepared;
}

// Runs the method on the prepared job and writes its files into `staging`.
JobOutcome reconstruct_prepared(ReconstructionMethod& method, const ReconstructionJob& job,
                                const PreparedJob& prepared,
                                const ReconstructionOutputOptions& output, StagingFolder& staging,
                                const JobControl& control) {
  const inversion::ProgressCallback progress = [&control](const inversion::Progress& p) {
    control.cancellation.throw_if_requested();
    if (control.progress) control.progress(p);
    control.cancellation.throw_if_requested();
  };
  JobOutcome outcome;
  outcome.result = method.run(prepared.photo, prepared.class_index, prepared.camera, progress);
  // The photo was prepared and segmented here, not in the method: their time counts as the
  // method's would (the segmentation's has its own entry, job_mask.h).
  outcome.result.timings.prepare += prepared.prepare_seconds;
  outcome.result.timings.total += prepared.prepare_seconds + prepared.mask_origin.seconds;
  outcome.result.cpu_timings.prepare += prepared.prepare_cpu_seconds;
  outcome.result.cpu_timings.total +=
      prepared.prepare_cpu_seconds + prepared.mask_origin.cpu_seconds;
  control.cancellation.throw_if_requested();
  outcome.written = write_reconstruction(staging, method.template_mesh(), outcome.result,
                                         method.options(), job.photo, prepared.original,
                                         method.model(), output, method.direct_options(),
                                         &prepared.mask_origin);
  for (const std::string& warning : prepared.mask_origin.warnings) {
    outcome.warnings.push_back("mask: " + warning);
  }
  outcome.warnings.insert(outcome.warnings.end(), outcome.result.warnings.begin(),
                          outcome.result.warnings.end());
  if (outcome.written.texture_summary.warning) {
    outcome.warnings.push_back(*outcome.written.texture_summary.warning);
  }
  for (const std::string& warning : outcome.written.mesh_checks.warnings) {
    outcome.warnings.push_back("output mesh: " + warning);
  }
  return outcome;
}

}  // namespace

JobCamera JobCamera::from_file(CameraFrame frame, const std::string& path) {
  JobCamera camera;
  camera.frame = frame;
  camera.file = path;
  return camera;
}

JobCamera JobCamera::in_memory(CameraFrame frame, const WeakPerspectiveCamera<float>& value) {
  JobCamera camera;
  camera.frame = frame;
  camera.camera = value;
  return camera;
}

JobOutcome stage_reconstruction_job(ReconstructionMethod& method, const ReconstructionJob& job,
                                    const ReconstructionOutputOptions& output,
                                    StagingFolder& staging, const JobControl& control) {
  validate(output);
  control.cancellation.throw_if_requested();
  const PreparedJob prepared = prepare_job(method, job);
  return reconstruct_prepared(method, job, prepared, output, staging, control);
}

JobOutcome run_reconstruction_job(ReconstructionMethod& method, const ReconstructionJob& job,
                                  const ReconstructionOutputOptions& output,
                                  const JobControl& control) {
  validate(output);
  control.cancellation.throw_if_requested();
  // The input is checked before the output folder is made, so bad input leaves nothing behind.
  const PreparedJob prepared = prepare_job(method, job);
  FolderContents contents = reconstruction_folder_contents();
  // A given mask that is the output folder's mask.png is the user's, not an earlier segmented
  // one: the folder must not be replaced (and the mask removed) as if it were ours.
  std::error_code ignored;
  if (job.mask && std::filesystem::equivalent(*job.mask, job.output / "mask.png", ignored)) {
    contents.files.erase(std::remove(contents.files.begin(), contents.files.end(), "mask.png"),
                         contents.files.end());
  }
  StagingFolder staging(job.output, contents);
  JobOutcome outcome = reconstruct_prepared(method, job, prepared, output, staging, control);
  control.cancellation.throw_if_requested();
  staging.commit();
  return outcome;
}

}  // namespace meshinv::reconstruction
