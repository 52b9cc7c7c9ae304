#include "core/evaluation/evaluation_run.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "core/evaluation/evaluation_report.h"
#include "core/evaluation/item_input.h"
#include "core/evaluation/item_record.h"
#include "geometry/error.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::evaluation;
namespace fs = std::filesystem;

namespace {

const fs::path kSamples = fs::path(MESHINV_TEST_DATA_DIR) / ".." / ".." / "samples";

dataset::DatasetRow row(const std::string& id, const std::string& split,
                        const std::string& status = "ok") {
  dataset::DatasetRow r;
  r.id = id;
  r.split = split;
  r.status = status;
  return r;
}

void write_record(const fs::path& folder, const std::string& json) {
  fs::create_directories(folder);
  std::ofstream(folder / kItemRecordFile) << json;
}

// A dataset folder: the real car photo, mask and camera of samples/photos and the real chicken
// OBJ (textured) as the ground truth; rows name them relative to the folder.
dataset::DatasetRow car_row(const test::ScratchFolder& folder, const std::string& id) {
  const fs::path photos = kSamples / "photos";
  const fs::path root(folder.file(""));
  fs::copy_file(photos / "torcs-car4-trb1_0006.png", root / "car.png",
                fs::copy_options::skip_existing);
  fs::copy_file(photos / "torcs-car4-trb1_0006_mask.png", root / "car_mask.png",
                fs::copy_options::skip_existing);
  fs::copy_file(photos / "torcs-car4-trb1_0006_camera.json", root / "car.json",
                fs::copy_options::skip_existing);
  fs::create_directories(root / "chicken");
  for (const char* name : {"chicken.obj", "chicken.mtl", "chicken.jpg"}) {
    fs::copy_file(test::data_path(std::string("real/chicken/") + name), root / "chicken" / name,
                  fs::copy_options::skip_existing);
  }
  dataset::DatasetRow r = row(id, "val");
  r.photo = "car.png";
  r.mask = "car_mask.png";
  r.camera = "car.json";
  r.gt_mesh = "chicken/chicken.obj";
  return r;
}

}  // namespace

TEST_CASE("evaluation rows: the split and limit in manifest order, then shard and resume") {
  const std::vector<dataset::DatasetRow> manifest = {row("a", "val"), row("t", "train"),
                                                     row("b", "val"), row("s", "val", "skipped"),
                                                     row("c", "val"), row("d", "val")};
  std::vector<std::string> ids;
  for (const auto& r : select_rows(manifest, dataset::Split::val, 4)) ids.push_back(r.id);
  CHECK(ids == std::vector<std::string>{"a", "b", "s", "c"});
  CHECK(select_rows(manifest, dataset::Split::all, 0).size() == 6);
  CHECK(select_rows(manifest, dataset::Split::train, 0).size() == 1);

  const test::ScratchFolder scratch;
  const std::vector<dataset::DatasetRow> rows = select_rows(manifest, dataset::Split::val, 0);
  // Done: b has item.json. A folder without item.json (an interrupted item) is not done.
  write_record(fs::path(scratch.file("items")) / "b", "{}");
  fs::create_directories(fs::path(scratch.file("items")) / "c");
  CHECK(rows_to_evaluate(rows, scaleout::Shard{0, 1}, scratch.file("items")) ==
        std::vector<size_t>{0, 3, 4});
  // Shard 0/2 takes rows 0, 2, 4 (a, s, d): s is skipped in the manifest.
  CHECK(rows_to_evaluate(rows, scaleout::Shard{0, 2}, scratch.file("items")) ==
        std::vector<size_t>{0, 4});
  CHECK(rows_to_evaluate(rows, scaleout::Shard{1, 2}, scratch.file("items")) ==
        std::vector<size_t>{3});
}

TEST_CASE("evaluation method check: one output folder holds one method's items") {
  const test::ScratchFolder scratch;
  const fs::path items(scratch.file("items"));
  check_one_method(items.string(), "no_prior");  // no folder yet: nothing to check
  write_record(items / "a", R"({"id": "a"})");   // before the method field: the GAN inversion
  write_record(items / "b", R"({"id": "b", "method": "gan_inversion"})");
  fs::create_directories(items / "pending");  // no item.json: not an item of any method
  check_one_method(items.string(), "gan_inversion");
  CHECK(record_method(read_json_object((items / "a" / kItemRecordFile).string())) ==
        "gan_inversion");
  CHECK_THROWS_WITH_AS(check_one_method(items.string(), "no_prior"),
                       doctest::Contains(((items / "a" / kItemRecordFile).string() +
                                          ": was written by method gan_inversion, this run is "
                                          "no_prior")
                                             .c_str()),
                       Error);
  std::ofstream(items / "b" / kItemRecordFile) << "[1, 2";
  CHECK_THROWS_WITH_AS(read_json_object((items / "b" / kItemRecordFile).string()),
                       doctest::Contains("is not valid JSON"), Error);
}

TEST_CASE("evaluation item input: real files read, bad ones named with the problem") {
  const test::ScratchFolder scratch;
  const dataset::DatasetRow good = car_row(scratch, "good");
  const ItemInput input = read_item_input(scratch.file(""), good);
  CHECK(input.photo.photo.width == input.truth.mask.width);
  CHECK(input.truth.mesh.faces.rows() > 100);
  CHECK(input.truth.mesh.uvs.rows() > 0);

  // A camera path that is a folder (std::ios_base::failure inside the reader, finding F1).
  dataset::DatasetRow folder_camera = good;
  folder_camera.camera = "chicken";
  CHECK_THROWS_WITH_AS(read_item_input(scratch.file(""), folder_camera),
                       doctest::Contains((scratch.file("chicken") + ": is not a file").c_str()),
                       Error);

  // The chicken with one coordinate beyond ±1e6 (finding F3).
  std::ifstream in(scratch.file("chicken/chicken.obj"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t first_vertex = text.find("\nv ") + 1;
  text.replace(first_vertex, text.find('\n', first_vertex) - first_vertex, "v 1.5 2e7 0");
  std::ofstream(scratch.file("chicken/far.obj")) << text;
  dataset::DatasetRow far = good;
  far.gt_mesh = "chicken/far.obj";
  CHECK_THROWS_WITH_AS(
      read_item_input(scratch.file(""), far),
      doctest::Contains(
          (scratch.file("chicken/far.obj") + ": vertex 0 has y = 2e+07, beyond ±1e6").c_str()),
      Error);
  // Non-finite coordinates (finding F17), as a PLY keeps them.
  MatrixX3fR vertices = input.truth.mesh.vertices;
  vertices(7, 0) = std::numeric_limits<float>::infinity();
  CHECK_THROWS_WITH_AS(check_ground_truth_vertices("m.ply", vertices),
                       "m.ply: vertex 7 has x = inf: the coordinates must be finite", Error);
  vertices(7, 0) = 1e6f;  // the bound itself is allowed
  check_ground_truth_vertices("m.ply", vertices);
}

TEST_CASE("evaluation run on a real tiny manifest: good rows done, a bad row only its failure") {
  const test::ScratchFolder scratch;
  std::vector<dataset::DatasetRow> rows = {car_row(scratch, "good"), car_row(scratch, "nomask")};
  rows[1].mask = "nothere.png";
  inversion::InversionOptions options;
  options.init_samples = 4;
  options.init_finalists = 2;
  options.iterations = {2, 2, 2, 2};
  options.threads = 1;
  reconstruction::ReconstructionMethod method(
      (kSamples / "models" / "cars_small.safetensors").string(), options);
  ItemSettings settings;
  settings.metrics.surface.samples = 300;
  settings.metrics.voxel_resolution = 8;
  const std::string items = scratch.file("items");
  int reported = 0;
  const RunOutcome outcome =
      evaluate_rows(method, rows, rows_to_evaluate(rows, scaleout::Shard{0, 1}, items),
                    scratch.file(""), items, settings,
                    [&](const dataset::DatasetRow& r, const nlohmann::ordered_json* record,
                        const std::string* failure) {
                      ++reported;
                      CHECK((r.id == "good") == (record != nullptr));
                      CHECK((r.id == "nomask") == (failure != nullptr));
                    });
  CHECK(reported == 2);
  CHECK(outcome.evaluated == 1);
  REQUIRE(outcome.failures.count("nomask") == 1);
  CHECK(outcome.failures.at("nomask").find("nothere.png") != std::string::npos);
  CHECK_FALSE(fs::exists(fs::path(items) / "nomask"));
  for (const char* file : {"mesh.obj", "mesh.png", "report.json", "overlay.png", "novel_views.png",
                           "grid_row.png", "z.npy", "item.json"}) {
    CHECK_MESSAGE(fs::exists(fs::path(items) / "good" / file), file);
  }
  const nlohmann::ordered_json record =
      read_json_object((fs::path(items) / "good" / kItemRecordFile).string());
  CHECK(record["id"] == "good");
  CHECK(record["method"] == "gan_inversion");
  CHECK(record["camera_source"] == "dataset");
  CHECK(record["metrics"]["chamfer_l2"].get<double>() > 0);
  CHECK(record["metrics"]["voxel_iou"]["resolution"] == 8);
  // The input view's fidelity, the same numbers as the item's report.json.
  const nlohmann::ordered_json& input_view = record["metrics"]["input_view"];
  CHECK(input_view["pixels"].get<int>() > 1000);
  CHECK(input_view["psnr"].get<double>() > 0);
  CHECK(input_view["ssim"].get<double>() > -1);
  CHECK(input_view["mean_colour_error"].get<double>() < 1);
  CHECK(read_json_object((fs::path(items) / "good" / "report.json").string())["input_view"] ==
        input_view);
  const nlohmann::ordered_json report = evaluation_report_json({}, {record}, {});
  CHECK(report["summary"]["input_view_psnr"]["count"] == 1);
  CHECK(report["summary"]["input_view_colour_error"]["mean"] == input_view["mean_colour_error"]);
  // Resume: the done row is not redone; the report covers it and the failure.
  CHECK(rows_to_evaluate(rows, scaleout::Shard{0, 1}, items) == std::vector<size_t>{1});
  const DoneRows done = collect_done_rows(rows, items, outcome.failures, 8);
  CHECK(done.records.size() == 1);
  REQUIRE(done.skipped.size() == 1);
  CHECK(done.skipped[0].id == "nomask");
  CHECK(done.grid.size() == 1);
  CHECK(done.pending == 0);
}
