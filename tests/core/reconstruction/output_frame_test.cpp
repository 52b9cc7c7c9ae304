#include "core/reconstruction/output_frame.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/reconstruction/overlay.h"
#include "core/reconstruction/reconstruction_job.h"
#include "core/render/render_input.h"
#include "core/render/renderer.h"
#include "geometry/camera_json.h"
#include "geometry/error.h"
#include "geometry/image_io.h"
#include "geometry/mesh_arrays.h"
#include "geometry/mesh_io.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::reconstruction;
namespace fs = std::filesystem;

namespace {

const fs::path kSamples = fs::path(MESHINV_TEST_DATA_DIR) / ".." / ".." / "samples";

// The README's car photo with its mask, through the bundled prior in a few iterations.
JobOutcome reconstruct_sample(const fs::path& output, OutputFrame frame) {
  inversion::InversionOptions options;
  options.init_samples = 4;
  options.init_finalists = 2;
  options.iterations = {3, 2};
  options.threads = 1;
  ReconstructionMethod method((kSamples / "models" / "cars_small.safetensors").string(), options);
  ReconstructionJob job;
  job.photo = (kSamples / "photos" / "torcs-car4-trb1_0006.png").string();
  job.mask = (kSamples / "photos" / "torcs-car4-trb1_0006_mask.png").string();
  job.output = output;
  ReconstructionOutputOptions output_options;
  output_options.frame = frame;
  return run_reconstruction_job(method, job, output_options);
}

struct WrittenRender {
  Image picture, mask;
  MatrixX3fR vertices;
};

// mesh.obj with mesh.png (read back through OpenMesh and OIIO) rendered with camera.json.
WrittenRender render_written(const fs::path& folder, int size) {
  const render::RenderInput input =
      render::read_render_input((folder / "mesh.obj").string(), std::nullopt, false, {});
  const WeakPerspectiveCamera<float> camera = read_camera_json((folder / "camera.json").string());
  render::RenderSettings settings;
  settings.width = settings.height = size;
  settings.soft_silhouette = false;
  settings.threads = 1;
  render::Renderer renderer(settings);
  const render::RenderResult& r = renderer.render(
      project(camera, input.mesh.vertices, QuaternionMode::normalized), input.mesh, input.texture);
  return {r.image, r.hard_mask, input.mesh.vertices};
}

double mean_absolute_difference(const Image& a, const Image& b) {
  double sum = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) sum += std::abs(a.pixels[i] - b.pixels[i]);
  return sum / double(a.pixels.size());
}

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST_CASE("the upright frame turns the model's up to +y and its front to +z") {
  const prior::ModelAxes cars;  // up +z, front +y
  const Eigen::Matrix3f r =
      output_frame_rotation(OutputFrame::upright, cars, {}).toRotationMatrix();
  CHECK((r * Eigen::Vector3f::UnitZ()).isApprox(Eigen::Vector3f::UnitY()));
  CHECK((r * Eigen::Vector3f::UnitY()).isApprox(Eigen::Vector3f::UnitZ()));
  CHECK((r * Eigen::Vector3f::UnitX()).isApprox(-Eigen::Vector3f::UnitX()));
  prior::ModelAxes y_up;
  y_up.up = Eigen::Vector3f::UnitY();
  y_up.front = Eigen::Vector3f::UnitZ();
  CHECK(output_frame_rotation(OutputFrame::upright, y_up, {}).toRotationMatrix().isIdentity(1e-6f));
  CHECK(output_frame_rotation(OutputFrame::canonical, cars, {}).toRotationMatrix().isIdentity());
  CHECK(parse_output_frame("photo") == OutputFrame::photo);
  CHECK_THROWS_WITH_AS(parse_output_frame("Upright"),
                       "must be upright, photo or canonical, got \"Upright\"", Error);
}

TEST_CASE("the written mesh and camera.json render the same picture in every frame") {
  const test::ScratchFolder folder;
  std::map<OutputFrame, WrittenRender> renders;
  std::map<OutputFrame, JobOutcome> outcomes;
  for (const OutputFrame frame :
       {OutputFrame::canonical, OutputFrame::upright, OutputFrame::photo}) {
    const fs::path out = folder.file(output_frame_name(frame));
    outcomes[frame] = reconstruct_sample(out, frame);
    renders[frame] = render_written(out, outcomes[frame].result.input.image.width);
    const auto report = read_json(out / "report.json");
    CHECK(report["frame"]["name"] == output_frame_name(frame));
    CHECK(report["frame"]["model_up_axis"] == "+z");
    const WeakPerspectiveCamera<float> written = read_camera_json((out / "camera.json").string());
    CHECK(report["frame"]["camera"]["scale"].get<float>() == written.scale);
  }
  const WrittenRender& canonical = renders[OutputFrame::canonical];
  const inversion::InversionResult& result = outcomes[OutputFrame::canonical].result;
  // The canonical pair is the inversion's own render (the mask the solved camera gives).
  CHECK(inversion::mask_iou(result.rendered_mask, canonical.mask) > 0.99);
  for (const OutputFrame frame : {OutputFrame::upright, OutputFrame::photo}) {
    INFO(output_frame_name(frame));
    const WrittenRender& other = renders[frame];
    CHECK(inversion::mask_iou(canonical.mask, other.mask) > 0.999);
    CHECK(mean_absolute_difference(canonical.picture, other.picture) < 1e-3);
  }
  // Upright: (x, y, z) → (−x, z, y) for the cars' up +z, front +y.
  const MatrixX3fR& c = canonical.vertices;
  const MatrixX3fR& u = renders[OutputFrame::upright].vertices;
  REQUIRE(c.rows() == u.rows());
  CHECK(u.col(0).isApprox(-c.col(0), 1e-5f));
  CHECK(u.col(1).isApprox(c.col(2), 1e-5f));
  CHECK(u.col(2).isApprox(c.col(1), 1e-5f));
  // Photo: the mesh in NDC axes, unscaled: NDC xy = s · (x, y) + (tx, −ty), nearer = larger z.
  const WeakPerspectiveCamera<float>& solved = result.camera;
  const MatrixX3fR ndc = project(solved, c, QuaternionMode::normalized);
  const MatrixX3fR& p = renders[OutputFrame::photo].vertices;
  for (Eigen::Index i = 0; i < c.rows(); ++i) {
    const Eigen::Vector2f expected =
        solved.scale * Eigen::Vector2f(p(i, 0), p(i, 1)) + Eigen::Vector2f(solved.tx, -solved.ty);
    CHECK((Eigen::Vector2f(ndc(i, 0), ndc(i, 1)) - expected).norm() < 1e-4f);
  }
}

TEST_CASE("overlay.png: photo, opaque render, blend and silhouette difference side by side") {
  const test::ScratchFolder folder;
  const JobOutcome outcome = reconstruct_sample(folder.file("out"), OutputFrame::upright);
  const inversion::InversionResult& result = outcome.result;
  const Image overlay = read_image(folder.file("out/overlay.png"));
  const int side = result.input.image.width;
  constexpr int kGap = 4;  // contact_sheet's, around and between the panels
  CHECK(overlay.width == kOverlayPanels * side + (kOverlayPanels + 1) * kGap);
  CHECK(overlay.height == side + 2 * kGap);
  const auto panel = [&](int k, int x, int y, int c) {
    return overlay.at(kGap + k * (side + kGap) + x, kGap + y, c);
  };
  const InputView& view = outcome.written.input_view;
  int covered = 0;
  for (int y = 0; y < side; ++y) {
    for (int x = 0; x < side; ++x) {
      const bool rendered = view.mask.at(x, y, 0) >= 0.5f;
      const bool masked = result.input.mask.at(x, y, 0) >= 0.5f;
      for (int c = 0; c < 3; ++c) {
        // 8-bit PNG: half a level of rounding.
        REQUIRE(std::abs(panel(0, x, y, c) - result.input.image.at(x, y, c)) < 0.003f);
        // Panel 2 is opaque: the render's own colours wherever it covers, no photo through it.
        REQUIRE(std::abs(panel(1, x, y, c) - view.picture.at(x, y, c)) < 0.003f);
        const float blend = rendered
                                ? 0.5f * (result.input.image.at(x, y, c) + view.picture.at(x, y, c))
                                : result.input.image.at(x, y, c);
        REQUIRE(std::abs(panel(2, x, y, c) - blend) < 0.003f);
      }
      covered += rendered && masked;
      if (rendered && masked) CHECK(panel(3, x, y, 1) > 0.7f);
      if (masked && !rendered) CHECK(panel(3, x, y, 0) > 0.8f);
      if (rendered && !masked) CHECK(panel(3, x, y, 2) > 0.9f);
    }
  }
  CHECK(covered > 1000);
  // The numbers of the input view in report.json.
  REQUIRE(view.fidelity);
  CHECK(view.fidelity->pixels == covered);
  std::ifstream in(folder.file("out/report.json"));
  const auto report = nlohmann::json::parse(in);
  CHECK(report["input_view"]["pixels"] == covered);
  CHECK(report["input_view"]["psnr"].get<double>() == doctest::Approx(view.fidelity->psnr));
  CHECK(report["input_view"]["ssim"].get<double>() > 0);
  CHECK(report["input_view"]["mean_colour_error"].get<double>() < 1);
}
