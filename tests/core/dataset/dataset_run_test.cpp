// A whole `dataset render` run (core/dataset/dataset_run.h) on the real CC0 chicken and a missing
// asset: the skipped asset reported, the manifest, report and pictures written, and a rerun that
// keeps every finished item with the same files.
#include "core/dataset/dataset_run.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/dataset/dataset_manifest.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::dataset;

namespace {

namespace fs = std::filesystem;

std::string file_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace

TEST_CASE("dataset run: a real asset rendered, a missing one skipped, a rerun keeps the items") {
  test::ScratchFolder folder;
  const fs::path assets = folder.file("assets");
  fs::create_directories(assets / "chicken");
  for (const char* name : {"chicken.obj", "chicken.mtl", "chicken.jpg"}) {
    fs::copy_file(test::data_path(std::string("real/chicken/") + name), assets / "chicken" / name);
  }
  const fs::path table = folder.file("table.csv");
  std::ofstream(table) << "id,source,axes,texture,split,note\n"
                       << "hen,chicken/chicken.obj,\"x,y,z\",,val,\n"
                       << "gone,missing/gone.obj,\"x,y,z\",,train,\n";
  DatasetRunSettings s;
  s.assets = assets.string();
  s.table = table.string();
  s.photos = (assets / "backgrounds").string();
  s.backgrounds = "plain";
  s.entries = read_asset_table(s.table);
  s.out = folder.file("out");
  s.views = 2;
  s.size = 32;
  std::vector<std::string> skipped;
  int pending = -1, last = 0;
  const DatasetRunHooks hooks{[&](const std::string& what, const std::string& reason) {
                                skipped.push_back(what + ": " + reason);
                              },
                              [&](int count) { pending = count; },
                              [&](int count, double) { last = std::max(last, count); }};

  const DatasetRunCounts first = run_dataset(s, hooks);
  REQUIRE(skipped.size() == 1);
  CHECK(skipped[0].rfind("asset gone: ", 0) == 0);
  CHECK(skipped[0].find("asset file does not exist") != std::string::npos);
  CHECK(pending == 2);
  CHECK(last == 2);
  CHECK(first.items == 4);
  CHECK(first.rendered == 2);
  CHECK(first.resumed == 0);
  CHECK(first.val == 2);
  CHECK(first.train == 0);
  CHECK(first.skipped == 2);
  const std::vector<DatasetRow> rows = read_dataset_manifest((s.out / "manifest.csv").string());
  REQUIRE(rows.size() == 4);
  CHECK(rows[0].id == "hen_0000");
  CHECK(rows[0].status == "ok");
  CHECK(rows[2].status == "skipped");
  CHECK(fs::exists(s.out / "contact_sheet.png"));
  CHECK(fs::exists(s.out / "assets" / "canonical_views.png"));
  const nlohmann::json report = nlohmann::json::parse(file_bytes(s.out / "report.json"));
  CHECK(report["counts"]["ok"] == 2);
  CHECK(report["counts"]["skipped"] == 2);
  CHECK(report["options"]["split"] == "all");
  CHECK(report["skipped"][0]["id"] == "gone_0000");

  const std::string photo = file_bytes(s.out / rows[1].photo);
  CHECK(!photo.empty());
  const DatasetRunCounts second = run_dataset(s, hooks);
  CHECK(second.resumed == 2);
  CHECK(second.rendered == 0);
  CHECK(pending == 0);
  CHECK(second.val == 2);
  CHECK(file_bytes(s.out / rows[1].photo) == photo);
}
