#pragma once
// The inputs of reconstruction-job tests: a small generator saved as a model file, a photo of one
// of its samples with its mask and camera, tiny inversion options, and a job over them.
#include <filesystem>
#include <string>
#include <vector>

#include "core/inversion/synthetic_photo.h"
#include "core/prior/generator_file.h"
#include "core/prior/latent_sampling.h"
#include "core/reconstruction/reconstruction_job.h"
#include "core/render/turntable.h"
#include "geometry/camera_json.h"
#include "geometry/image_io.h"
#include "tests/core/inversion/small_generator.h"
#include "tests/test_support.h"

namespace meshinv::test {

inline constexpr int kJobImageSize = 128;  // side of the photo and of the inversion renders

// A model file of the small test generator with `classes` classes (0: unconditional), a photo of
// one of its samples (class 0) with its mask, and the camera of that photo, in `folder`.
struct JobInputs {
  std::string model, photo, mask, camera;
  WeakPerspectiveCamera<float> photo_camera;
};

inline JobInputs write_job_inputs(const ScratchFolder& folder, int classes) {
  JobInputs inputs{folder.file("model.safetensors"),
                   folder.file("photo.png"),
                   folder.file("mask.png"),
                   folder.file("camera.json"),
                   {}};
  prior::GeneratorConfig config = small_inversion_config();
  config.class_count = classes;
  prior::Generator generator(config);
  generator.initialize_weights(7);
  prior::save_generator(inputs.model, generator);
  inputs.photo_camera = render::turntable_views(12)[1].camera;
  inputs.photo_camera.scale = 0.55f;
  const nn::Tensor z = prior::sample_latent(1, config.latent_dim, 3, std::nullopt);
  const std::vector<std::int64_t> sample_classes =
      classes > 0 ? std::vector<std::int64_t>{0} : std::vector<std::int64_t>{};
  const inversion::SyntheticPhoto sample = inversion::render_generator_sample(
      generator, z, sample_classes, inputs.photo_camera, kJobImageSize);
  write_image(inputs.photo, sample.photo);
  write_image(inputs.mask, sample.mask);
  write_camera_json(inputs.camera, inputs.photo_camera);
  return inputs;
}

inline inversion::InversionOptions tiny_options() {
  inversion::InversionOptions options;
  options.image_size = kJobImageSize;
  options.init_samples = 2;
  options.init_finalists = 1;
  options.iterations = {2, 1};
  options.refinement.iterations = 2;
  options.threads = 1;
  return options;
}

inline reconstruction::ReconstructionJob job_for(const JobInputs& inputs,
                                                 const std::filesystem::path& output) {
  reconstruction::ReconstructionJob job;
  job.photo = inputs.photo;
  job.mask = inputs.mask;
  job.camera =
      reconstruction::JobCamera::from_file(reconstruction::CameraFrame::photo, inputs.camera);
  job.class_source = "--class";
  job.output = output;
  return job;
}

}  // namespace meshinv::test
