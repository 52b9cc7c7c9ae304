#include "plugin/meshinv_facade.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "core/inversion/synthetic_photo.h"
#include "core/prior/generator_file.h"
#include "core/prior/latent_sampling.h"
#include "core/reconstruction/default_model.h"
#include "core/render/turntable.h"
#include "core/segment/default_segmenter.h"
#include "geometry/camera_json.h"
#include "geometry/image_io.h"
#include "tests/core/inversion/small_generator.h"
#include "tests/core/segment/red_segmenter.h"
#include "tests/test_support.h"

using namespace meshinv;
namespace fs = std::filesystem;

namespace {

constexpr int kClass = 2;

// A model file, a photo of one of its samples with its mask, and the camera, in `folder`.
struct Inputs {
  std::string model, photo, mask, empty_mask, camera;
};

Inputs write_inputs(const test::ScratchFolder& folder) {
  Inputs inputs{folder.file("model.safetensors"), folder.file("photo.png"), folder.file("mask.png"),
                folder.file("empty_mask.png"), folder.file("camera.json")};
  auto generator = test::small_inversion_generator(7);
  prior::save_generator(inputs.model, *generator);
  WeakPerspectiveCamera<float> camera = render::turntable_views(12)[1].camera;
  camera.scale = 0.55f;
  const nn::Tensor z = prior::sample_latent(1, generator->config().latent_dim, 3, std::nullopt);
  const inversion::SyntheticPhoto sample =
      inversion::render_generator_sample(*generator, z, {kClass}, camera, 128);
  write_image(inputs.photo, sample.photo);
  write_image(inputs.mask, sample.mask);
  write_image(inputs.empty_mask, Image(128, 128, 1));
  write_camera_json(inputs.camera, camera);
  return inputs;
}

facade::ReconstructRequest fast_request(const Inputs& inputs, const std::string& output) {
  facade::ReconstructRequest request;
  request.photo = inputs.photo;
  request.mask = inputs.mask;
  request.model = inputs.model;
  request.class_index = kClass;
  request.camera = inputs.camera;
  request.iterations = "2,1";
  request.init_samples = 2;
  request.refine_iterations = 2;
  request.output_folder = output;
  return request;
}

}  // namespace

TEST_CASE("facade reconstructs a textured mesh with wedge UVs and reports progress") {
  const test::ScratchFolder folder;
  const Inputs inputs = write_inputs(folder);
  facade::ReconstructRequest request = fast_request(inputs, folder.file("out"));
  request.texture_size = 32;
  std::vector<int> percents;
  const facade::ReconstructResult result =
      facade::reconstruct_textured_mesh(request, [&](int percent, const std::string& what) {
        CHECK(!what.empty());
        percents.push_back(percent);
        return true;
      });
  REQUIRE_MESSAGE(result.ok(), result.error);
  const size_t faces = result.mesh.faces.size() / 3;
  CHECK(result.mesh.vertices.size() == 482 * 3);
  CHECK(faces == 960);
  CHECK(result.mesh.wedge_uvs.size() == faces * 3 * 2);
  const auto& faces_of = result.mesh.faces;
  CHECK(std::all_of(faces_of.begin(), faces_of.end(), [](int v) { return v >= 0 && v < 482; }));
  const auto& uvs = result.mesh.wedge_uvs;
  CHECK(std::all_of(uvs.begin(), uvs.end(), [](float uv) { return uv >= 0 && uv <= 1; }));
  CHECK(fs::path(result.mesh.texture_path).is_absolute());
  const Image texture = read_image(result.mesh.texture_path);
  CHECK(texture.width == 32);
  CHECK(texture.height == 32);
  CHECK(fs::exists(folder.file("out/report.json")));
  CHECK(result.summary.front().rfind("mask IoU", 0) == 0);
  CHECK(std::any_of(result.summary.begin(), result.summary.end(), [](const std::string& line) {
    return line.rfind("texture: photo 32x32 (seen ", 0) == 0;  // the photo texture by default
  }));
  CHECK(std::any_of(result.summary.begin(), result.summary.end(), [](const std::string& line) {
    // precision auto by default: the time line says which ran
    return line.find(", fp32 generator products (") != std::string::npos ||
           line.find(", bf16 generator products (") != std::string::npos;
  }));
  const nlohmann::json report =
      nlohmann::json::parse(std::ifstream(folder.file("out/report.json")));
  CHECK(report["options"]["precision_requested"] == "auto");
  REQUIRE(!percents.empty());
  CHECK(percents.front() == 0);
  CHECK(percents.back() == 100);
  CHECK(std::is_sorted(percents.begin(), percents.end()));
}

TEST_CASE("facade reports bad input as a message and writes nothing") {
  const test::ScratchFolder folder;
  const Inputs inputs = write_inputs(folder);
  const std::string output = folder.file("out");
  auto error_of = [&](facade::ReconstructRequest request) {
    const facade::ReconstructResult result = facade::reconstruct_textured_mesh(request);
    CHECK(!fs::exists(output));
    CHECK(result.mesh.vertices.empty());
    return result.error;
  };
  facade::ReconstructRequest request = fast_request(inputs, output);
  request.photo = folder.file("missing.png");
  CHECK(error_of(request).find("missing.png") != std::string::npos);
  request = fast_request(inputs, output);
  request.mask = inputs.empty_mask;
  CHECK(error_of(request).find("empty_mask.png: mask is empty") != std::string::npos);
  {
    std::ofstream truncated(folder.file("truncated.safetensors"), std::ios::binary);
    std::ifstream model(inputs.model, std::ios::binary);
    std::vector<char> head(1000);
    model.read(head.data(), std::streamsize(head.size()));
    truncated.write(head.data(), model.gcount());
  }
  request = fast_request(inputs, output);
  request.model = folder.file("truncated.safetensors");
  CHECK(error_of(request).find("truncated.safetensors") != std::string::npos);
  request = fast_request(inputs, output);
  request.class_index = -1;
  CHECK(error_of(request).find("class-conditional") != std::string::npos);
  request = fast_request(inputs, output);
  request.iterations = "1,2,3,4,5";
  CHECK(error_of(request).find("iterations per stage") != std::string::npos);
  request = fast_request(inputs, output);
  request.texture_size = -1;
  CHECK(error_of(request).find("texture size") != std::string::npos);
  request = fast_request(inputs, output);
  request.refine_iterations = -1;
  CHECK(error_of(request).find("refinement iterations") != std::string::npos);
  request = fast_request(inputs, output);
  request.precision = "fp16";
  CHECK(error_of(request).find("products precision: expected fp32, bf16 or auto") !=
        std::string::npos);
}

TEST_CASE("facade stops when the progress function says so") {
  const test::ScratchFolder folder;
  const Inputs inputs = write_inputs(folder);
  int calls = 0;
  const facade::ReconstructResult result = facade::reconstruct_textured_mesh(
      fast_request(inputs, folder.file("out")), [&](int percent, const std::string&) {
        ++calls;
        return percent < 50;
      });
  CHECK(result.error == "cancelled");
  CHECK(calls > 1);
  CHECK(!fs::exists(folder.file("out")));
}

TEST_CASE("default model comes from MESHINV_MODEL when it names a file") {
  const test::ScratchFolder folder;
  const Inputs inputs = write_inputs(folder);
  const char* saved = std::getenv(reconstruction::kModelEnvironmentVariable);
  const std::string previous = saved != nullptr ? saved : "";
  std::string error;
  ::setenv(reconstruction::kModelEnvironmentVariable, inputs.model.c_str(), 1);
  CHECK(facade::default_model_path(error) == inputs.model);
  CHECK(error.empty());
  facade::ReconstructRequest request = fast_request(inputs, folder.file("out"));
  request.model.clear();
  CHECK(facade::reconstruct_textured_mesh(request).ok());
  ::setenv(reconstruction::kModelEnvironmentVariable, folder.file("nowhere").c_str(), 1);
  CHECK(facade::default_model_path(error).empty());
  CHECK(error.find("nowhere: no such model file") != std::string::npos);
  if (saved != nullptr) {
    ::setenv(reconstruction::kModelEnvironmentVariable, previous.c_str(), 1);
  } else {
    ::unsetenv(reconstruction::kModelEnvironmentVariable);
  }
}

TEST_CASE("facade segments the mask when none is given and the photo is opaque") {
  const test::ScratchFolder folder;
  const Inputs inputs = write_inputs(folder);
  // A red disc on grey-blue: the known-output segmenter's object (red_segmenter.h).
  Image photo(128, 128, 3);
  for (int y = 0; y < 128; ++y) {
    for (int x = 0; x < 128; ++x) {
      photo.at(x, y, 0) = std::hypot(x + 0.5 - 64, y + 0.5 - 66) < 30 ? 1.0f : 0.0f;
      photo.at(x, y, 1) = 0.4f;
      photo.at(x, y, 2) = 0.6f;
    }
  }
  const std::string disc = folder.file("disc.png");
  write_image(disc, photo);
  const char* saved = std::getenv(segment::kSegmenterEnvironmentVariable);
  const std::string previous = saved != nullptr ? saved : "";
  // The filter has no segmenter parameter: the default lookup, here MESHINV_SEGMENTER.
  ::setenv(segment::kSegmenterEnvironmentVariable, test::write_red_segmenter(folder).c_str(), 1);
  facade::ReconstructRequest request = fast_request(inputs, folder.file("out"));
  request.photo = disc;
  request.mask.clear();
  const facade::ReconstructResult result = facade::reconstruct_textured_mesh(request);
  CHECK_MESSAGE(result.ok(), result.error);
  const Image mask = read_image(folder.file("out/mask.png"));
  CHECK(mask.width == 128);
  std::ifstream report_file(folder.file("out/report.json"));
  const nlohmann::json report = nlohmann::json::parse(report_file);
  CHECK(report["mask_source"] == "segmented");
  CHECK(report["segmentation"]["segmenter"] == folder.file("red.safetensors"));
  // The projection filter takes its mask the same way, and says so.
  facade::ProjectRequest projection;
  projection.mesh = result.mesh;
  projection.photo = disc;
  projection.camera = inputs.camera;
  projection.texture_size = 32;
  projection.output_texture = folder.file("projected.png");
  const facade::ProjectResult projected = facade::project_photo_onto_mesh(projection);
  REQUIRE_MESSAGE(projected.ok(), projected.error);
  CHECK(std::count_if(
            projected.summary.begin(), projected.summary.end(),
            [](const std::string& line) { return line.rfind("mask: segmented", 0) == 0; }) == 1);
  // Without the weights: refused, saying how to fetch them or to give a mask; nothing written.
  ::setenv(segment::kSegmenterEnvironmentVariable, folder.file("nowhere.safetensors").c_str(), 1);
  request.output_folder = folder.file("refused");
  const facade::ReconstructResult refused = facade::reconstruct_textured_mesh(request);
  CHECK(refused.error.find("scripts/fetch-segmenter.sh") != std::string::npos);
  CHECK(refused.error.find("or give a mask instead") != std::string::npos);
  CHECK(!fs::exists(folder.file("refused")));
  if (saved != nullptr) {
    ::setenv(segment::kSegmenterEnvironmentVariable, previous.c_str(), 1);
  } else {
    ::unsetenv(segment::kSegmenterEnvironmentVariable);
  }
}

TEST_CASE("facade projects a photo onto a mesh's texture atlas") {
  const test::ScratchFolder folder;
  const Inputs inputs = write_inputs(folder);
  facade::ReconstructRequest reconstruct = fast_request(inputs, folder.file("out"));
  const facade::ReconstructResult mesh = facade::reconstruct_textured_mesh(reconstruct);
  REQUIRE_MESSAGE(mesh.ok(), mesh.error);
  facade::ProjectRequest request;
  request.mesh = mesh.mesh;
  request.photo = inputs.photo;
  request.mask = inputs.mask;
  request.camera = inputs.camera;
  request.texture_size = 48;
  request.output_texture = folder.file("projected.png");
  const facade::ProjectResult result = facade::project_photo_onto_mesh(request);
  REQUIRE_MESSAGE(result.ok(), result.error);
  CHECK(result.visible_fraction > 0.05);
  CHECK(result.visible_fraction < 0.95);
  const Image texture = read_image(result.texture_path);
  CHECK(texture.width == 48);
  CHECK(texture.channels == 4);

  facade::ProjectRequest bad = request;
  bad.mesh.wedge_uvs.clear();
  CHECK(facade::project_photo_onto_mesh(bad).error.find("mesh arrays disagree") !=
        std::string::npos);
  bad = request;
  bad.camera.clear();
  CHECK(facade::project_photo_onto_mesh(bad).error.find("no camera given") != std::string::npos);
  bad = request;
  bad.mesh.faces[4] = 100000;
  CHECK(facade::project_photo_onto_mesh(bad).error.find("names vertex 100000") !=
        std::string::npos);
}

namespace {

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// report.json without the figures that measure time.
nlohmann::json report_without_timings(const std::string& path) {
  std::ifstream in(path);
  nlohmann::json report = nlohmann::json::parse(in);
  report.erase("timings_seconds");
  report.erase("cpu_seconds");
  for (nlohmann::json& stage : report["stages"]) {
    stage.erase("seconds");
    stage.erase("cpu_seconds");
  }
  return report;
}

}  // namespace

TEST_CASE(
    "the facade and `meshinv reconstruct` give the same answer for the same model and class") {
  const test::ScratchFolder folder;
  const Inputs inputs = write_inputs(folder);
  const facade::ReconstructResult result =
      facade::reconstruct_textured_mesh(fast_request(inputs, folder.file("facade")));
  REQUIRE_MESSAGE(result.ok(), result.error);
  const std::string command =
      std::string(MESHINV_CLI) + " reconstruct " + inputs.photo + " --mask " + inputs.mask +
      " --model " + inputs.model + " --class " + std::to_string(kClass) + " --camera " +
      inputs.camera + " --iterations 2,1 --init-samples 2 --refine 2 --seed 1234 --quiet -o " +
      folder.file("cli");
  REQUIRE(std::system(command.c_str()) == 0);
  for (const char* file : {"mesh.obj", "mesh.png", "mesh.ply", "camera.json", "z.npy"}) {
    CHECK_MESSAGE(file_text(folder.file(std::string("facade/") + file)) ==
                      file_text(folder.file(std::string("cli/") + file)),
                  file);
  }
  CHECK(report_without_timings(folder.file("facade/report.json")) ==
        report_without_timings(folder.file("cli/report.json")));
}
