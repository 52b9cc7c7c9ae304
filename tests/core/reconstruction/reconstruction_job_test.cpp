#include "core/reconstruction/reconstruction_job.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/inversion/synthetic_photo.h"
#include "core/prior/generator_file.h"
#include "core/prior/latent_sampling.h"
#include "core/reconstruction/default_model.h"
#include "core/reconstruction/photo_texture.h"
#include "core/render/turntable.h"
#include "geometry/camera_json.h"
#include "geometry/error.h"
#include "geometry/image_io.h"
#include "tests/core/reconstruction/job_inputs.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::reconstruction;
namespace fs = std::filesystem;
using Json = nlohmann::json;

using test::job_for;
using test::JobInputs;
using test::tiny_options;
using test::write_job_inputs;

namespace {

std::vector<std::string> entries(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) {
    names.push_back(entry.path().filename().string());
  }
  return names;
}

Json read_json(const fs::path& path) {
  std::ifstream in(path);
  return Json::parse(in);
}

std::string error_of(ReconstructionMethod& method, const ReconstructionJob& job) {
  try {
    run_reconstruction_job(method, job, {});
  } catch (const Error& error) {
    return error.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a job writes every file of the reconstruction and a report naming its inputs") {
  const test::ScratchFolder folder;
  const JobInputs inputs = write_job_inputs(folder, 5);
  ReconstructionMethod method(inputs.model, tiny_options());
  ReconstructionJob job = job_for(inputs, folder.file("out"));
  job.class_index = 2;
  std::vector<std::string> phases;
  JobControl control;
  control.progress = [&](const inversion::Progress& p) {
    if (phases.empty() || phases.back() != p.phase) phases.push_back(p.phase);
  };
  const JobOutcome outcome = run_reconstruction_job(method, job, {}, control);
  for (const char* name :
       {"mesh.obj", "mesh.mtl", "mesh.png", "mesh.ply", "report.json", "turntable.png",
        "overlay.png", "loss.svg", "camera.json", "z.npy", "texture_sources.png"}) {
    CHECK_MESSAGE(fs::file_size(folder.file(std::string("out/") + name)) > 0, name);
  }
  CHECK(entries(folder.file("out")).size() == 11);  // nothing staged left
  CHECK(outcome.written.mesh_path == folder.file("out/mesh.obj"));
  CHECK(phases == std::vector<std::string>{"init", "stage 1", "stage 2", "refine"});
  const Json report = read_json(folder.file("out/report.json"));
  CHECK(report["method"] == "gan_inversion");
  CHECK(report["photo"] == inputs.photo);
  CHECK(report["model"]["path"] == inputs.model);
  CHECK(report["class"] == 2);
  CHECK(report["camera_source"] == "given");
  CHECK(report["mask_iou"].get<double>() == doctest::Approx(outcome.result.mask_iou));
  CHECK(outcome.result.timings.prepare > 0);  // the photo's preparation, done by the job
}

TEST_CASE("a job on the bundled prior reconstructs the README's sample car") {
  const test::ScratchFolder folder;
  const fs::path samples = fs::path(MESHINV_TEST_DATA_DIR) / ".." / ".." / "samples" / "photos";
  inversion::InversionOptions options = tiny_options();
  options.image_size = inversion::kInversionImageSize;
  options.camera_search.refine_iterations = 5;
  ReconstructionMethod method(default_model_path(), options);
  CHECK(method.model().config.class_count == 0);
  ReconstructionJob job;
  job.photo = (samples / "torcs-car4-trb1_0006.png").string();
  job.mask = (samples / "torcs-car4-trb1_0006_mask.png").string();
  job.output = folder.file("car");
  const JobOutcome outcome = run_reconstruction_job(method, job, {});
  CHECK(outcome.written.mesh.n_vertices() == 962);  // the 31-ring car template
  CHECK(outcome.result.camera_estimate.has_value());
  CHECK(outcome.result.mask_iou > 0.3);
  const Json report = read_json(folder.file("car/report.json"));
  CHECK(report["class"] == -1);
  CHECK(report["camera_source"] == "estimated from the mask");
  CHECK(report["model"]["path"] == default_model_path());
}

TEST_CASE("the class rule on real model files: conditional, one-class, unconditional") {
  const test::ScratchFolder folder;
  SUBCASE("a class-conditional model needs the class, in range") {
    const JobInputs inputs = write_job_inputs(folder, 5);
    ReconstructionMethod method(inputs.model, tiny_options());
    ReconstructionJob job = job_for(inputs, folder.file("out"));
    CHECK(error_of(method, job) == "the model is class-conditional: give --class in [0, 5)");
    job.class_index = 7;
    CHECK(error_of(method, job) == "class 7 (--class) is out of range [0, 5)");
    CHECK(!fs::exists(folder.file("out")));
  }
  SUBCASE("a one-class model uses its class without being told") {
    const JobInputs inputs = write_job_inputs(folder, 1);
    ReconstructionMethod method(inputs.model, tiny_options());
    ReconstructionJob job = job_for(inputs, folder.file("out"));
    job.class_index = 1;
    CHECK(error_of(method, job).find("one class: --class must be 0") != std::string::npos);
    CHECK(!fs::exists(folder.file("out")));
    job.class_index.reset();
    CHECK(run_reconstruction_job(method, job, {}).result.class_index == 0);
    CHECK(read_json(folder.file("out/report.json"))["class"] == 0);
  }
  SUBCASE("an unconditional model refuses a class") {
    const JobInputs inputs = write_job_inputs(folder, 0);
    ReconstructionMethod method(inputs.model, tiny_options());
    ReconstructionJob job = job_for(inputs, folder.file("out"));
    job.class_index = 0;
    job.class_source = "the class column";
    CHECK(error_of(method, job) == "the model is unconditional: the class column does not apply");
    job.class_index.reset();
    CHECK(run_reconstruction_job(method, job, {}).result.class_index == -1);
  }
}

TEST_CASE("the no-prior baseline runs without a class, whatever a list's column says") {
  inversion::InversionOptions options = tiny_options();
  inversion::DirectFitOptions direct;
  direct.template_rings = 16;
  direct.texture_resolution = 32;
  const ReconstructionMethod method(std::nullopt, options, direct);
  CHECK(method.kind() == inversion::InversionMethod::no_prior);
  CHECK(method.model().path.empty());
  CHECK(method.resolve_class(3, "the class column") == std::nullopt);
  CHECK(method.resolve_class(std::nullopt, "the class column") == std::nullopt);
}

TEST_CASE("the staging form writes nothing visible until the caller commits") {
  const test::ScratchFolder folder;
  const JobInputs inputs = write_job_inputs(folder, 5);
  ReconstructionMethod method(inputs.model, tiny_options());
  ReconstructionJob job = job_for(inputs, folder.file("ignored"));
  job.class_index = 1;
  {
    StagingFolder staging(folder.file("item"));
    const JobOutcome outcome = stage_reconstruction_job(method, job, {}, staging);
    // Staged beside the output folder, which appears only at the commit.
    CHECK(!fs::exists(folder.file("item")));
    CHECK(fs::path(staging.file("report.json")).parent_path().filename().string().front() == '.');
    CHECK(fs::exists(staging.file("report.json")));
    std::ofstream(staging.file("extra.json")) << "{}\n";  // the caller's own file
    staging.commit();
    CHECK(outcome.written.report_path == folder.file("item/report.json"));
  }
  CHECK(fs::exists(folder.file("item/report.json")));
  CHECK(fs::exists(folder.file("item/mesh.obj")));
  CHECK(fs::exists(folder.file("item/extra.json")));
  CHECK(!fs::exists(folder.file("ignored")));
}

TEST_CASE("a cancelled job throws Cancelled and leaves nothing in the output folder") {
  const test::ScratchFolder folder;
  const JobInputs inputs = write_job_inputs(folder, 5);
  ReconstructionMethod method(inputs.model, tiny_options());
  ReconstructionJob job = job_for(inputs, folder.file("out"));
  job.class_index = 0;
  std::atomic<bool> stop{true};
  JobControl control{{}, Cancellation(stop)};
  CHECK_THROWS_AS(run_reconstruction_job(method, job, {}, control), Cancelled);
  CHECK(!fs::exists(folder.file("out")));

  stop = false;
  int reports = 0;
  control.progress = [&](const inversion::Progress& p) {
    ++reports;
    if (p.phase == "stage 1") stop = true;  // the host says stop in the middle
  };
  CHECK_THROWS_AS(run_reconstruction_job(method, job, {}, control), Cancelled);
  CHECK(reports > 1);
  CHECK(!fs::exists(folder.file("out")));
}

TEST_CASE("a camera in the photo's frame, from a file or in memory, is the crop's converted") {
  const test::ScratchFolder folder;
  const JobInputs inputs = write_job_inputs(folder, 5);
  ReconstructionMethod method(inputs.model, tiny_options());
  ReconstructionJob job = job_for(inputs, folder.file("file"));
  job.class_index = 1;
  const JobOutcome from_file = run_reconstruction_job(method, job, {});
  job.camera = JobCamera::in_memory(CameraFrame::photo, inputs.photo_camera);
  job.output = folder.file("memory");
  const JobOutcome in_memory = run_reconstruction_job(method, job, {});
  const inversion::PreparedPhoto prepared = inversion::prepare_photo(
      read_image(inputs.photo), read_image(inputs.mask), test::kJobImageSize);
  job.camera = JobCamera::in_memory(CameraFrame::crop,
                                    inversion::camera_in_crop(inputs.photo_camera, prepared));
  job.output = folder.file("crop");
  const JobOutcome in_crop = run_reconstruction_job(method, job, {});
  CHECK(from_file.result.vertices == in_memory.result.vertices);
  CHECK(in_crop.result.vertices == in_memory.result.vertices);
  CHECK(in_crop.result.initial_camera.scale == from_file.result.initial_camera.scale);
}

TEST_CASE("a job's errors name the user's file") {
  const test::ScratchFolder folder;
  const JobInputs inputs = write_job_inputs(folder, 5);
  ReconstructionMethod method(inputs.model, tiny_options());
  ReconstructionJob job = job_for(inputs, folder.file("out"));
  job.class_index = 1;
  // An empty mask.
  job.mask = folder.file("empty_mask.png");
  write_image(*job.mask, Image(test::kJobImageSize, test::kJobImageSize, 1));
  CHECK(error_of(method, job).rfind(*job.mask + ": ", 0) == 0);
  job.mask = folder.file("missing_mask.png");
  CHECK(error_of(method, job).find("missing_mask.png") != std::string::npos);
  CHECK(!fs::exists(folder.file("out")));
}

TEST_CASE("a non-square photo with its camera reconstructs as its square centre does") {
  // The photo between two white margins of 16 columns: its isotropic NDC frame is the square
  // photo's, so the crop, the crop camera and the reconstruction are the same.
  const test::ScratchFolder folder;
  const JobInputs inputs = write_job_inputs(folder, 5);
  ReconstructionMethod method(inputs.model, tiny_options());
  ReconstructionJob job = job_for(inputs, folder.file("square"));
  job.class_index = 1;
  const JobOutcome square = run_reconstruction_job(method, job, {});
  constexpr int kMargin = 16;
  const Image photo = read_image(inputs.photo), mask = read_image(inputs.mask);
  Image wide_photo(test::kJobImageSize + 2 * kMargin, test::kJobImageSize, 3), wide_mask(test::kJobImageSize + 2 * kMargin, test::kJobImageSize, 1);
  std::fill(wide_photo.pixels.begin(), wide_photo.pixels.end(), 1.0f);  // white beside the car
  for (int y = 0; y < test::kJobImageSize; ++y) {
    for (int x = 0; x < test::kJobImageSize; ++x) {
      for (int c = 0; c < 3; ++c) wide_photo.at(x + kMargin, y, c) = photo.at(x, y, c);
      wide_mask.at(x + kMargin, y, 0) = mask.at(x, y, 0);
    }
  }
  job.photo = folder.file("wide.png");
  job.mask = folder.file("wide_mask.png");
  write_image(*job.mask, wide_mask);
  write_image(job.photo, wide_photo);
  job.output = folder.file("wide");
  const JobOutcome wide = run_reconstruction_job(method, job, {});
  CHECK(wide.result.input.crop.x0 == doctest::Approx(square.result.input.crop.x0 + kMargin));
  CHECK(wide.result.vertices == square.result.vertices);
  // The same photo pixels, sampled at positions computed from another crop origin (rounding).
  CHECK((wide.written.texture.values - square.written.texture.values).cwiseAbs().maxCoeff() <
        1e-4f);
  const Image wide_png = read_image(folder.file("wide/mesh.png"));
  const Image square_png = read_image(folder.file("square/mesh.png"));
  REQUIRE(wide_png.pixels.size() == square_png.pixels.size());
  float largest = 0;
  for (size_t i = 0; i < wide_png.pixels.size(); ++i) {
    largest = std::max(largest, std::abs(wide_png.pixels[i] - square_png.pixels[i]));
  }
  CHECK(largest <= 1.5f / 255);
}

TEST_CASE("a job writes the photo texture, its sources and their fractions") {
  const test::ScratchFolder folder;
  const JobInputs inputs = write_job_inputs(folder, 5);
  ReconstructionMethod method(inputs.model, tiny_options());
  ReconstructionJob job = job_for(inputs, folder.file("photo"));
  job.class_index = 1;
  const JobOutcome photo = run_reconstruction_job(method, job, {});
  const Image texture = read_image(folder.file("photo/mesh.png"));
  CHECK(texture.width == kDefaultPhotoTextureSize);
  CHECK(texture.height == kDefaultPhotoTextureSize);
  CHECK(photo.written.texture.width == kDefaultPhotoTextureSize);
  const Image sources = read_image(folder.file("photo/texture_sources.png"));
  CHECK(sources.width == kDefaultPhotoTextureSize);
  const Json report = read_json(folder.file("photo/report.json"));
  const Json& t = report["texture"];
  CHECK(t["requested"] == "photo");
  CHECK(t["source"] == "photo");
  CHECK(t["size"] == kDefaultPhotoTextureSize);
  const double seen = t["fractions"]["seen"], mirrored = t["fractions"]["mirrored"],
               generated = t["fractions"]["generated"];
  CHECK(seen > 0.2);
  CHECK(seen + mirrored + generated == doctest::Approx(1.0));
  CHECK(t["warning"].is_null());

  // --texture generated: the method's texture as before, no sources picture.
  ReconstructionOutputOptions model_texture;
  model_texture.texture = TextureSource::generated;
  job.output = folder.file("generated");
  const JobOutcome by_model = run_reconstruction_job(method, job, model_texture);
  CHECK(by_model.written.texture.values == by_model.result.texture.values);
  CHECK(read_image(folder.file("generated/mesh.png")).width == by_model.result.texture.width);
  CHECK(!fs::exists(folder.file("generated/texture_sources.png")));
  CHECK(read_json(folder.file("generated/report.json"))["texture"]["source"] == "generated");
}

TEST_CASE(
    "a job whose final camera sees nothing of the mesh warns and writes the generated texture") {
  const test::ScratchFolder folder;
  const JobInputs inputs = write_job_inputs(folder, 5);
  inversion::InversionOptions options = tiny_options();
  options.camera_fine_tuning = inversion::CameraFineTuning::off;  // keep the given camera to the end
  ReconstructionMethod method(inputs.model, options);
  ReconstructionJob job = job_for(inputs, folder.file("out"));
  job.class_index = 1;
  WeakPerspectiveCamera<float> away = inputs.photo_camera;
  away.tx += 30.0f;  // the mesh lands far outside the photo
  job.camera = JobCamera::in_memory(CameraFrame::photo, away);
  const JobOutcome outcome = run_reconstruction_job(method, job, {});
  const auto warning = std::find_if(
      outcome.warnings.begin(), outcome.warnings.end(),
      [](const std::string& w) { return w.find("generated texture") != std::string::npos; });
  REQUIRE_MESSAGE(warning != outcome.warnings.end(), "no texture warning");
  CHECK(outcome.written.texture_summary.written == TextureSource::generated);
  const Json report = read_json(folder.file("out/report.json"));
  CHECK(report["texture"]["source"] == "generated");
  CHECK(report["texture"]["warning"] == *warning);
  const Image texture = read_image(folder.file("out/mesh.png"));
  CHECK(texture.width == kDefaultPhotoTextureSize);
  float brightest = 0;
  for (const float v : texture.pixels) brightest = std::max(brightest, v);
  CHECK(brightest > 0.0f);  // not an empty texture
}
