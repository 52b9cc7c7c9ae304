// The facade over meshinv for the MeshLab plugin (meshinv_facade.h): plain data over the core's
// reconstruction job and photo projection (core/reconstruction), the code `meshinv reconstruct`
// runs; the host's "stop" answer sets the job's Cancellation.
#include "plugin/meshinv_facade.h"

#include <atomic>
#include <filesystem>
#include <new>
#include <optional>

#include "core/reconstruction/default_model.h"
#include "core/reconstruction/job_progress.h"
#include "core/reconstruction/photo_projection.h"
#include "core/reconstruction/reconstruction_job.h"
#include "core/reconstruction/result_summary.h"
#include "geometry/error.h"
#include "geometry/mesh_from_arrays.h"
#include "geometry/user_paths.h"
#include "plugin/facade_mesh.h"

namespace meshinv::facade {
namespace {

namespace fs = std::filesystem;

// Percentages of the steps around the inversion; the inversion gets the range between.
constexpr int kModelLoaded = 3, kInversionDone = 95;

std::optional<std::string> optional_path(const std::string& path) {
  return path.empty() ? std::nullopt : std::optional(path);
}

inversion::InversionOptions inversion_options(const ReconstructRequest& request) {
  inversion::InversionOptions options;
  if (request.seed < 0) throw Error("the seed must be ≥ 0");
  options.seed = std::uint64_t(request.seed);
  options.init_samples = request.init_samples;
  options.refinement.iterations = request.refine_iterations;
  options.camera_fine_tuning =
      inversion::camera_fine_tuning_of(false, request.fine_tune_given_camera);
  try {
    options.iterations = inversion::parse_stage_iterations(request.iterations);
  } catch (const Error& error) {
    throw Error(std::string("iterations per stage: ") + error.what());
  }
  if (!request.vgg.empty()) inversion::use_vgg_weights(options, request.vgg);
  try {
    options.precision = nn::parse_precision_request(request.precision);
  } catch (const Error& error) {
    throw Error(std::string("products ") + error.what());
  }
  options.early_stop.enabled = request.early_stop;
  if (!(request.reverse_texture_weight >= 0)) throw Error("the reverse texture weight must be ≥ 0");
  // 0 keeps the options as they are (the term off), so the report matches the CLI's default.
  if (request.reverse_texture_weight > 0) {
    inversion::set_reverse_texture_weight(options, request.reverse_texture_weight);
  }
  inversion::validate(options);
  return options;
}

void reconstruct(const ReconstructRequest& request, const ProgressFunction& progress,
                 ReconstructResult& out) {
  if (request.photo.empty()) throw Error("no photo given");
  const inversion::InversionOptions options = inversion_options(request);
  reconstruction::ReconstructionOutputOptions output;
  output.mesh.subdivision_levels = request.subdivision_levels;
  if (request.sqrt3_subdivision) output.mesh.scheme = postprocess::SubdivisionScheme::sqrt3;
  output.texture_size = request.texture_size;
  try {
    output.frame = reconstruction::parse_output_frame(request.frame);
  } catch (const Error& error) {
    throw Error(std::string("frame ") + error.what());
  }
  output.texture = request.photo_texture ? reconstruction::TextureSource::photo
                                         : reconstruction::TextureSource::generated;
  reconstruction::ReconstructionJob job;
  job.photo = request.photo;
  job.mask = optional_path(request.mask);
  if (!request.camera.empty()) {
    job.camera =
        reconstruction::JobCamera::from_file(reconstruction::CameraFrame::crop, request.camera);
  }
  if (request.class_index >= 0) job.class_index = request.class_index;
  out.output_folder =
      request.output_folder.empty() ? default_output_folder(request.photo) : request.output_folder;
  job.output = out.output_folder;

  reconstruction::JobPercentMeter meter(progress, options, !job.camera, kModelLoaded,
                                        kInversionDone);
  reconstruction::JobControl control{std::ref(meter), meter.cancellation()};
  meter.report(0, "loading the model");
  reconstruction::ReconstructionMethod method(
      request.model.empty() ? reconstruction::default_model_path() : request.model, options);
  meter.report(kModelLoaded, "reading the photo and the mask, inverting");
  const reconstruction::JobOutcome outcome =
      reconstruction::run_reconstruction_job(method, job, output, control);
  out.mesh = textured_mesh(outcome.written.mesh, outcome.written.texture_path);
  out.mesh_file =
      fs::absolute(fs::path(out.output_folder) / "mesh.ply").lexically_normal().string();
  out.summary = reconstruction::reconstruction_summary(outcome, out.output_folder);
  meter.report(100, "done");  // a "stop" now comes too late to undo anything
}

void project(const ProjectRequest& request, const ProgressFunction& progress, ProjectResult& out) {
  std::atomic<bool> stop{false};  // a "stop" at 100 % comes too late to undo anything
  const auto report = [&](int percent, const char* what) {
    if (progress && !progress(percent, what)) stop = true;
  };
  report(0, "projecting the photo onto the texture (Embree visibility)");
  reconstruction::PhotoProjectionRequest projection;
  projection.photo = request.photo;
  projection.mask = optional_path(request.mask);
  projection.camera = request.camera;
  projection.texture_size = request.texture_size;
  projection.output = request.output_texture.empty() ? default_projection_path(request.photo)
                                                     : request.output_texture;
  const reconstruction::PhotoProjection projected = reconstruction::project_photo_file(
      mesh_from_arrays(mesh_arrays(request.mesh)), projection, Cancellation(stop));
  out.texture_path = fs::absolute(projection.output).lexically_normal().string();
  out.visible_fraction = projected.texture.visible_fraction();
  out.summary =
      reconstruction::projection_summary(projected, request.texture_size, out.texture_path);
  report(100, "done");
}

// Runs `work` on a Result; whatever it throws becomes the error of an empty Result: no exception
// reaches MeshLab.
template <class Result, class Work>
Result guarded(Work&& work) noexcept {
  Result result;
  std::string error;
  try {
    work(result);
    return result;
  } catch (const std::bad_alloc&) {
    error = "out of memory";
  } catch (const std::filesystem::filesystem_error& e) {
    error = filesystem_error_message(e);
  } catch (const std::exception& e) {
    error = e.what();
  } catch (...) {
    error = "unexpected error";
  }
  result = Result();
  result.error = error;
  return result;
}

// "<photo folder>/<photo stem><suffix>"; empty only when out of memory (writing there says so).
std::string beside_photo(const std::string& photo, const std::string& suffix) noexcept {
  try {
    const fs::path path(photo);
    return (path.parent_path() / (path.stem().string() + suffix)).string();
  } catch (...) {
    return std::string();
  }
}

}  // namespace

ProjectResult project_photo_onto_mesh(const ProjectRequest& request,
                                      const ProgressFunction& progress) noexcept {
  return guarded<ProjectResult>([&](ProjectResult& out) { project(request, progress, out); });
}

ReconstructResult reconstruct_textured_mesh(const ReconstructRequest& request,
                                            const ProgressFunction& progress) noexcept {
  return guarded<ReconstructResult>(
      [&](ReconstructResult& out) { reconstruct(request, progress, out); });
}

std::string default_model_path(std::string& error) noexcept {
  try {
    error.clear();
    return reconstruction::default_model_path();
  } catch (const std::exception& e) {
    error = e.what();
  } catch (...) {
    error = "unexpected error";
  }
  return std::string();
}

std::string default_projection_path(const std::string& photo) noexcept {
  return beside_photo(photo, "_projected.png");
}

std::string default_output_folder(const std::string& photo) noexcept {
  return beside_photo(photo, "_meshinv");
}

}  // namespace meshinv::facade
