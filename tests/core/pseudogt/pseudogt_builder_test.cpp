// The pseudo-GT builder on a tiny real dataset: the template sphere rendered from three known
// cameras (photos, masks and cameras written as files, a dataset manifest beside them), built
// into a set that training's reader loads; a rerun keeps every item, byte for byte; a row whose
// camera is absurd (scale 1e30) is skipped naming its camera, the asset fitted on the rest.
#include "core/pseudogt/pseudogt_builder.h"

#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>

#include "core/dataset/dataset_manifest.h"
#include "core/pseudogt/pseudogt_set.h"
#include "core/pseudogt/pseudogt_summary.h"
#include "core/render/renderer.h"
#include "core/train/pseudogt_dataset.h"
#include "geometry/camera_json.h"
#include "geometry/mesh_arrays.h"
#include "geometry/template_sphere.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::pseudogt;

namespace {

namespace fs = std::filesystem;

WeakPerspectiveCamera<float> camera_at(float yaw, float scale) {
  WeakPerspectiveCamera<float> camera;
  camera.scale = scale;
  const Eigen::Quaternionf q = Eigen::AngleAxisf(0.3f, Eigen::Vector3f::UnitX()) *
                               Eigen::AngleAxisf(yaw, Eigen::Vector3f::UnitY());
  camera.quaternion = Eigen::Vector4f(q.w(), q.x(), q.y(), q.z());
  return camera;
}

// DIR/<name>.png (grey object on white), <name>_mask.png and <name>.json of the template sphere.
void write_view(const std::string& dir, const std::string& name,
                const WeakPerspectiveCamera<float>& camera) {
  const Mesh sphere = make_template_sphere(16);
  const MeshArrays mesh = extract_mesh_arrays(sphere);
  render::RenderSettings settings;
  settings.width = settings.height = 48;
  settings.soft_silhouette = false;
  render::Renderer renderer(settings);
  const PlanarMap texture(3, 2, 2);
  const Image mask = renderer.render(project(camera, mesh.vertices), mesh, texture).hard_mask;
  Image photo(48, 48, 3);
  for (size_t p = 0; p < mask.pixels.size(); ++p) {
    for (int c = 0; c < 3; ++c) photo.pixels[3 * p + c] = mask.pixels[p] > 0.5f ? 0.3f : 1.0f;
  }
  write_image(dir + "/" + name + ".png", photo);
  write_image(dir + "/" + name + "_mask.png", mask);
  write_camera_json(dir + "/" + name + ".json", camera);
}

dataset::DatasetRow row(const std::string& id, const std::string& view, const std::string& cam) {
  dataset::DatasetRow r;
  r.id = id;
  r.split = "train";
  r.asset = "sphere";
  r.photo = view + ".png";
  r.mask = view + "_mask.png";
  r.camera = cam + ".json";
  return r;
}

PseudoGtSettings tiny_settings(const std::string& output) {
  PseudoGtSettings s;
  s.output = output;
  s.resolution = 32;
  s.template_mesh = make_template_sphere(16);
  s.fit.iterations = 3;
  s.fit.fit_size = 32;
  s.fit.views_per_step = 2;
  return s;
}

struct Built {
  std::vector<PseudoGtInput> inputs;
  PseudoGtBuild build;
  PseudoGtSummary summary;
  int reported = 0;
};

Built build_set(const PseudoGtSettings& s, const std::string& manifest) {
  Built b;
  b.inputs = read_pseudogt_inputs(manifest, dataset::Split::train);
  b.build = build_pseudogt_items(
      s, b.inputs, 2, [&](const std::vector<size_t>& indices, const std::vector<ItemOutcome>&) {
        b.reported += int(indices.size());
      });
  SummaryOptions options;
  options.manifest = manifest;
  options.threads = 2;
  b.summary = write_pseudogt_summary(s, b.inputs, b.build, options);
  return b;
}

std::string file_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace

TEST_CASE("pseudo-GT builder: a per-asset set training reads, kept whole by a rerun") {
  test::ScratchFolder folder;
  const std::string ds = folder.file("ds");
  fs::create_directories(ds);
  write_view(ds, "a", camera_at(0.4f, 0.6f));
  write_view(ds, "b", camera_at(2.0f, 0.65f));
  write_view(ds, "c", camera_at(-1.2f, 0.6f));
  WeakPerspectiveCamera<float> absurd = camera_at(1.0f, 1e30f);
  write_camera_json(ds + "/absurd.json", absurd);
  dataset::write_dataset_manifest(
      ds + "/manifest.csv",
      {row("a", "a", "a"), row("bad", "b", "absurd"), row("b", "b", "b"), row("c", "c", "c")});
  const PseudoGtSettings s = tiny_settings(folder.file("pgt"));

  const Built first = build_set(s, ds + "/manifest.csv");
  CHECK(first.reported == 4);
  CHECK(first.summary.ok == 3);
  CHECK(first.summary.computed == 3);
  const ItemOutcome& bad = first.build.outcomes[1];
  CHECK_FALSE(bad.ok);
  CHECK(bad.reason.find(ds + "/absurd.json: camera \"scale\" must be in") == 0);
  REQUIRE(first.build.assets.size() == 1);
  CHECK(first.build.assets[0].record["views"] == 3);

  // The set as training reads it: the three items, the skipped one left out.
  const train::PseudoGtDataset set(folder.file("pgt"));
  CHECK(set.size() == 3);
  CHECK(set.texture_resolution() == 32);
  const train::PseudoGtSample sample = set.load(0, 16);
  CHECK(sample.id == "a");
  CHECK(sample.alpha.values.sum() > 0);
  CHECK(sample.mesh_map.values.allFinite());
  const std::vector<PseudoGtRow> rows = read_pseudogt_manifest(folder.file("pgt/manifest.csv"));
  REQUIRE(rows.size() == 4);
  CHECK(rows[1].reason == bad.reason);

  const std::string texture = file_bytes(folder.file("pgt/items/b/texture.png"));
  const std::string mesh_map = file_bytes(folder.file("pgt/items/b/mesh_map.npy"));
  const Built again = build_set(s, ds + "/manifest.csv");
  CHECK(again.summary.ok == 3);
  CHECK(again.summary.resumed == 3);
  CHECK(again.summary.computed == 0);
  CHECK(again.build.assets[0].resumed);
  CHECK(file_bytes(folder.file("pgt/items/b/texture.png")) == texture);
  CHECK(file_bytes(folder.file("pgt/items/b/mesh_map.npy")) == mesh_map);

  // An unfinished item redoes its asset, to the same bytes (the fit is seeded).
  fs::remove(folder.file("pgt/items/a/item.json"));
  const Built redo = build_set(s, ds + "/manifest.csv");
  CHECK(redo.summary.computed == 3);
  CHECK_FALSE(redo.build.assets[0].resumed);
  CHECK(file_bytes(folder.file("pgt/items/b/mesh_map.npy")) == mesh_map);
}

TEST_CASE("pseudo-GT builder: per-view items, and refused rows reported before any fit") {
  test::ScratchFolder folder;
  const std::string ds = folder.file("ds");
  fs::create_directories(ds);
  write_view(ds, "a", camera_at(0.4f, 0.6f));
  dataset::DatasetRow skipped = row("gone", "a", "a");
  skipped.status = "skipped";
  skipped.reason = "asset: no mesh";
  dataset::write_dataset_manifest(ds + "/manifest.csv",
                                  {row("a", "a", "a"), skipped, row("../up", "a", "a")});
  PseudoGtSettings s = tiny_settings(folder.file("pgt"));
  s.shape_fit = ShapeFit::per_view;
  const Built built = build_set(s, ds + "/manifest.csv");
  CHECK(built.summary.ok == 1);
  CHECK(built.build.assets.empty());
  CHECK(built.build.outcomes[1].reason == "dataset: asset: no mesh");
  CHECK(built.build.outcomes[2].reason == "id '../up' is not a usable folder name");
  CHECK(fs::exists(folder.file("pgt/items/a/item.json")));
  CHECK(fs::exists(folder.file("pgt/report.json")));
  CHECK(fs::exists(folder.file("pgt/contact_sheet.png")));
}
