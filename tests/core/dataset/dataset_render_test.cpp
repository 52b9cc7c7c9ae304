// The dataset's items and their rendering (core/dataset/dataset_render.h) on a synthetic prepared
// asset (the template sphere): the file layout, skipped assets, finished items found again, and
// files that do not depend on the thread count.
#include "core/dataset/dataset_render.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "core/dataset/dataset_view.h"
#include "geometry/template_sphere.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::dataset;

namespace {

namespace fs = std::filesystem;

PreparedAsset sphere_asset(const std::string& id, const std::string& reason = "") {
  PreparedAsset p;
  p.entry.id = id;
  p.entry.split = "val";
  p.reason = reason;
  if (reason.empty()) {
    p.mesh = two_sided(extract_mesh_arrays(make_template_sphere(16)));
    p.texture = PlanarMap(3, 4, 4);
    p.texture.values.setConstant(0.6f);
  }
  return p;
}

std::string file_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void make_folders(const fs::path& out) {
  for (const char* sub : {"photos", "masks", "cameras"}) fs::create_directories(out / sub);
}

}  // namespace

TEST_CASE("dataset items: the layout, and an unusable asset's items skipped with its reason") {
  test::ScratchFolder folder;
  const std::vector<PreparedAsset> assets = {sphere_asset("ball"),
                                             sphere_asset("broken", "broken.obj: no faces")};
  const std::vector<DatasetItem> items = plan_dataset_items(assets, 2, folder.file("out"));
  REQUIRE(items.size() == 4);
  const DatasetRow& row = items[1].row;
  CHECK(row.id == "ball_0001");
  CHECK(row.split == "val");
  CHECK(row.photo == "photos/ball_0001.png");
  CHECK(row.mask == "masks/ball_0001.png");
  CHECK(row.camera == "cameras/ball_0001.json");
  CHECK(row.gt_mesh == "assets/ball/mesh.obj");
  CHECK(row.status == "ok");
  CHECK_FALSE(items[1].done);
  CHECK(items[2].row.id == "broken_0000");
  CHECK(items[2].row.status == "skipped");
  CHECK(items[2].row.reason == "asset: broken.obj: no faces");
  CHECK(items[2].row.photo.empty());
}

TEST_CASE("dataset rendering: the same files on one thread and on three, finished items kept") {
  test::ScratchFolder folder;
  const std::vector<PreparedAsset> assets = {sphere_asset("ball"), sphere_asset("orb")};
  const Backgrounds backgrounds(BackgroundKind::plain, {});
  std::vector<std::vector<DatasetItem>> runs;
  for (const int threads : {1, 3}) {
    const fs::path out = folder.file("out" + std::to_string(threads));
    make_folders(out);
    std::vector<DatasetItem> items = plan_dataset_items(assets, 3, out.string());
    int last = 0;
    render_dataset_items(items, assets, backgrounds, {out.string(), 32, 5, threads},
                         [&](int count) { last = std::max(last, count); });
    CHECK(last == 6);
    for (const DatasetItem& item : items) CHECK(item.failure.empty());
    runs.push_back(items);
  }
  for (const DatasetItem& item : runs[0]) {
    for (const std::string& file : {item.row.photo, item.row.mask, item.row.camera}) {
      const std::string bytes = file_bytes(fs::path(folder.file("out1")) / file);
      CHECK(!bytes.empty());
      CHECK(bytes == file_bytes(fs::path(folder.file("out3")) / file));
    }
  }
  CHECK(file_bytes(fs::path(folder.file("out1")) / "photos/ball_0000.png") !=
        file_bytes(fs::path(folder.file("out1")) / "photos/ball_0001.png"));

  // A rerun finds the items finished; one whose camera is gone is rendered again, identically.
  const fs::path out = folder.file("out1");
  const std::string photo = file_bytes(out / "photos/orb_0002.png");
  fs::remove(out / "cameras/orb_0002.json");
  std::vector<DatasetItem> items = plan_dataset_items(assets, 3, out.string());
  int pending = 0;
  for (const DatasetItem& item : items) pending += item.done ? 0 : 1;
  CHECK(pending == 1);
  render_dataset_items(items, assets, backgrounds, {out.string(), 32, 5, 2}, [](int) {});
  CHECK(file_bytes(out / "photos/orb_0002.png") == photo);
  CHECK(fs::exists(out / "cameras/orb_0002.json"));
  CHECK(dataset_rows(items).size() == 6);
}
