// Real assets through assimp, the canonical frame, and `meshinv dataset render` end to end. Needs
// the assets that scripts/fetch-assets.sh fetches (scripts/test.sh fetches the small ones); the
// whole program exits 77 (ctest: skipped) when they are absent. TORCS cars are optional.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "core/dataset/dataset_manifest.h"
#include "core/dataset/dataset_view.h"
#include "geometry/assets/canonical_asset.h"
#include "geometry/assets/texture_atlas.h"
#include "geometry/camera_json.h"
#include "geometry/error.h"
#include "geometry/mesh_io.h"
#include "tests/test_support.h"

using namespace meshinv;
namespace fs = std::filesystem;

namespace {

const std::string kAssets = MESHINV_ASSETS_DIR;

const AssetEntry& table_entry(const std::string& id) {
  static const std::vector<AssetEntry> table = read_asset_table(MESHINV_ASSET_TABLE);
  for (const AssetEntry& e : table) {
    if (e.id == id) return e;
  }
  throw Error("no asset " + id + " in the table");
}

bool available(const std::string& id) {
  return fs::exists(fs::path(kAssets) / table_entry(id).source);
}

Eigen::Vector3f half_extents(const Mesh& mesh, Eigen::Vector3f* centre = nullptr) {
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e9f), hi = -lo;
  for (const auto v : mesh.vertices()) {
    const auto p = mesh.point(v);
    lo = lo.cwiseMin(Eigen::Vector3f(p[0], p[1], p[2]));
    hi = hi.cwiseMax(Eigen::Vector3f(p[0], p[1], p[2]));
  }
  if (centre) *centre = 0.5f * (lo + hi);
  return 0.5f * (hi - lo);
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int run(const std::string& command) {
  const int status = std::system((command + " > /dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST_CASE("real cars load through assimp into the canonical frame") {
  std::vector<std::string> ids = {"trigger-cordo_kitcar", "trigger-evo_wrc", "trigger-fox_wrc",
                                  "assimp-CesiumMilkTruck", "assimp-jeep1"};
  for (const std::string optional : {"torcs-155-DTM", "torcs-car1-stock1"}) {
    if (available(optional)) ids.push_back(optional);
  }
  for (const std::string& id : ids) {
    INFO(id);
    const CanonicalAsset asset = prepare_canonical_asset(table_entry(id), kAssets);
    const Mesh& mesh = asset.imported.mesh;
    CHECK(mesh.n_faces() > 300);
    CHECK(asset.imported.texture.width >= 64);
    CHECK(asset.imported.textured_materials >= 1);
    Eigen::Vector3f centre;
    const Eigen::Vector3f half = half_extents(mesh, &centre);
    CHECK(centre.norm() < 1e-5f);
    // Length (front at +y) is the largest extent, scaled to the template's radius 1; cars are
    // narrower than long and lower than wide... or about as high (the milk truck).
    CHECK(half.y() == doctest::Approx(kCanonicalHalfExtent));
    CHECK(half.x() < 0.75f);
    CHECK(half.z() < 0.75f);
    const bool game_car = id.rfind("trigger-", 0) == 0 || id.rfind("torcs-", 0) == 0;
    if (game_car) CHECK(half.z() < half.x() * 1.1f);
    // Bilateral symmetry at x = 0: mirrored vertices lie on the surface (units: half-length).
    MESSAGE(id << ": symmetry error mean " << asset.symmetry.mean << " max " << asset.symmetry.max);
    // TORCS stock cars carry a driver and asymmetric details: up to 1 % of the half-length.
    if (game_car) CHECK(asset.symmetry.mean < 0.02f);
    CHECK(asset.symmetry.mean < 0.05f);
  }
}

TEST_CASE("evo cars: the material their OBJ names has no texture, the table maps it by hand") {
  AssetEntry entry = table_entry("trigger-evo_wrc");
  REQUIRE(!entry.texture.empty());
  const CanonicalAsset mapped = prepare_canonical_asset(entry, kAssets);
  CHECK(mapped.imported.textured_materials == 1);
  REQUIRE(mapped.imported.notes.size() == 1);
  CHECK(mapped.imported.notes[0].find("evo_wrc.png") != std::string::npos);
  entry.texture.clear();
  const CanonicalAsset flat = prepare_canonical_asset(entry, kAssets);
  CHECK(flat.imported.textured_materials == 0);
  // One flat-colour patch: every corner's UV shows the material's diffuse colour.
  CHECK(flat.imported.texture.width <= 16);
  const Mesh& mesh = flat.imported.mesh;
  const auto colour_at = [&](Mesh::HalfedgeHandle h) {
    const auto uv = mesh.texcoord2D(h);
    return sample_texture(flat.imported.texture, uv[0], uv[1]);
  };
  const Eigen::Vector3f first = colour_at(*mesh.fh_range(*mesh.faces().begin()).begin());
  CHECK(first.minCoeff() > 0.1f);
  for (const auto f : mesh.faces()) {
    for (const auto h : mesh.fh_range(f)) CHECK((colour_at(h) - first).norm() < 1e-6f);
  }
}

TEST_CASE("atlas baking keeps the colours of a real texture next to a flat colour") {
  const Image truck =
      read_image(kAssets + "/assimp-testmodels/glTF/CesiumMilkTruck/CesiumMilkTruck.png");
  std::vector<AtlasPart> parts(2);
  parts[0].texture = &truck;
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> col(0, truck.width - 1), row(0, truck.height - 1);
  for (int i = 0; i < 500; ++i) {  // texel centres in the renderer's convention
    parts[0].uvs.emplace_back((float(col(rng)) + 0.5f) / float(truck.width),
                              1.0f - float(row(rng)) / float(truck.height - 1));
  }
  parts[1].colour = {0.9f, 0.1f, 0.1f};
  parts[1].uvs = {{0, 0}, {1, 0}, {1, 1}};
  const TextureAtlas atlas = bake_texture_atlas(parts, 4096);
  float worst = 0;
  for (size_t i = 0; i < parts[0].uvs.size(); ++i) {
    const Eigen::Vector2f& a = parts[0].uvs[i];
    const Eigen::Vector2f& b = atlas.uvs[0][i];
    worst = std::max(
        worst, (sample_texture(truck, a.x(), a.y()) - sample_texture(atlas.image, b.x(), b.y()))
                   .cwiseAbs()
                   .maxCoeff());
  }
  CHECK(worst < 2e-3f);
  const Eigen::Vector2f patch = atlas.uvs[1][0];
  CHECK((sample_texture(atlas.image, patch.x(), patch.y()) - parts[1].colour).norm() < 1e-6f);
}

TEST_CASE("bad assets fail with the file and the problem") {
  test::ScratchFolder scratch;
  AssetEntry entry;
  entry.rotation = Eigen::Matrix3f::Identity();
  auto fails_with = [&](const std::string& file, const std::string& text) {
    entry.source = file;
    INFO(file);
    CHECK_THROWS_WITH_AS(prepare_canonical_asset(entry, scratch.file("")),
                         doctest::Contains(text.c_str()), Error);
  };
  fails_with("missing.obj", "does not exist");
  {
    std::ofstream out(scratch.file("garbage.3ds"), std::ios::binary);
    for (int i = 0; i < 4096; ++i) out.put(char((i * 7919) & 0xff));
  }
  fails_with("garbage.3ds", "garbage.3ds");
  std::ofstream(scratch.file("no_uvs.obj")) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  fails_with("no_uvs.obj", "no texture coordinates");
  std::ofstream(scratch.file("point.obj"))
      << "v 1 1 1\nv 1 1 1\nv 1 1 1\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n";
  fails_with("point.obj", "point.obj");
  std::ofstream(scratch.file("lost.mtl")) << "newmtl m\nmap_Kd gone.png\n";
  std::ofstream(scratch.file("lost.obj"))
      << "mtllib lost.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl m\n"
         "f 1/1 2/2 3/3\n";
  fails_with("lost.obj", "gone.png");
}

TEST_CASE("dataset render: manifest, masks = renderer coverage, cameras, resume, bad asset") {
  test::ScratchFolder scratch;
  const fs::path assets = scratch.file("assets"), out = scratch.file("cars");
  fs::create_directories(assets / "broken");
  fs::create_symlink(fs::absolute(kAssets) / "trigger-rally", assets / "trigger-rally");
  fs::create_symlink(fs::absolute(kAssets) / "assimp-testmodels", assets / "assimp-testmodels");
  std::ofstream(assets / "broken" / "broken.obj") << "v 0 0 0\nf 1 1 1\n";
  // Two real photos are enough backgrounds (each run decodes all it is given).
  const fs::path photos = scratch.file("photos");
  fs::create_directories(photos);
  for (const char* name : {"darknet-dog.jpg", "darknet-eagle.jpg"}) {
    fs::create_symlink(fs::absolute(kAssets) / "backgrounds" / "darknet" / name, photos / name);
  }
  {
    std::ofstream table(assets / "cars.csv");
    table << "id,source,axes,texture,split,note\n";
    for (const std::string id : {"trigger-cordo_kitcar", "assimp-jeep1"}) {
      const AssetEntry& e = table_entry(id);
      table << e.id << "," << e.source << ",\"" << e.axes << "\"," << e.texture << "," << e.split
            << ",\n";
    }
    table << "broken,broken/broken.obj,\"x,y,z\",,train,\n";
  }
  const std::string command = std::string(MESHINV_CLI) + " dataset render " + assets.string() +
                              " -o " + out.string() + " --views 3 --size 64 --seed 4" +
                              " --photos " + photos.string() + " --quiet";
  REQUIRE(run(command + " --threads 2") == 0);

  const std::vector<dataset::DatasetRow> rows =
      dataset::read_dataset_manifest((out / "manifest.csv").string());
  REQUIRE(rows.size() == 9);
  int ok = 0;
  render::RenderSettings settings;
  settings.width = settings.height = 64;
  settings.soft_silhouette = false;
  render::Renderer renderer(settings);
  for (const dataset::DatasetRow& row : rows) {
    INFO(row.id);
    if (row.asset == "broken") {
      CHECK(row.status == "skipped");
      CHECK(row.reason.find("broken.obj") != std::string::npos);
      CHECK(row.photo.empty());
      continue;
    }
    REQUIRE(row.status == "ok");
    ++ok;
    CHECK(row.split == (row.asset == "assimp-jeep1" ? "val" : "train"));
    CHECK(row.gt_mesh == "assets/" + row.asset + "/mesh.obj");
    const Image photo = read_image((out / row.photo).string());
    const Image mask = read_mask((out / row.mask).string());
    CHECK(photo.width == 64);
    CHECK(photo.channels == 3);
    const WeakPerspectiveCamera<float> camera = read_camera_json((out / row.camera).string());
    const MeshFile gt = read_mesh((out / row.gt_mesh).string());
    REQUIRE(gt.has_wedge_uvs);
    // The mask is exactly the coverage of the GT mesh rendered with the written camera.
    const MeshArrays mesh = dataset::two_sided(extract_mesh_arrays(gt.mesh));
    PlanarMap texture(3, 2, 2);
    const MatrixX3fR ndc = project(camera, mesh.vertices);
    const render::RenderResult& r = renderer.render(ndc, mesh, texture);
    int differ = 0, covered = 0;
    for (size_t p = 0; p < mask.pixels.size(); ++p) {
      differ += (mask.pixels[p] > 0.5f) != (r.hard_mask.pixels[p] > 0.5f);
      covered += mask.pixels[p] > 0.5f;
    }
    CHECK(differ == 0);
    CHECK(covered > 100);
    // Camera round trip: every GT vertex projects inside the picture, next to a mask pixel.
    int off_mask = 0;
    for (Eigen::Index v = 0; v < ndc.rows(); ++v) {
      const float col = (ndc(v, 0) + 1) * 32 - 0.5f, rowf = (1 - ndc(v, 1)) * 32 - 0.5f;
      CHECK(std::abs(ndc(v, 0)) < 1);
      CHECK(std::abs(ndc(v, 1)) < 1);
      bool near = false;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int x = std::clamp(int(std::lround(col)) + dx, 0, 63);
          const int y = std::clamp(int(std::lround(rowf)) + dy, 0, 63);
          near = near || mask.at(x, y, 0) > 0.5f;
        }
      }
      off_mask += !near;
    }
    CHECK(off_mask <= ndc.rows() / 100);
  }
  CHECK(ok == 6);
  const auto report = nlohmann::json::parse(slurp(out / "report.json"));
  CHECK(report["counts"]["rendered"] == 6);
  CHECK(report["counts"]["skipped"] == 3);
  CHECK(report["timings"]["images_per_second"].get<double>() > 0);
  CHECK(fs::exists(out / "contact_sheet.png"));
  CHECK(fs::exists(out / "assets" / "canonical_views.png"));

  // Resume: nothing is rendered again and the files stay as they are.
  const std::string photo = slurp(out / rows[0].photo);
  REQUIRE(run(command + " --threads 2") == 0);
  const auto again = nlohmann::json::parse(slurp(out / "report.json"));
  CHECK(again["counts"]["rendered"] == 0);
  CHECK(again["counts"]["resumed"] == 6);
  CHECK(slurp(out / rows[0].photo) == photo);
  // A removed item is rendered again, identically; so is a fresh run on one thread.
  fs::remove(out / rows[1].camera);
  const std::string second = slurp(out / rows[1].photo);
  REQUIRE(run(command) == 0);
  CHECK(nlohmann::json::parse(slurp(out / "report.json"))["counts"]["rendered"] == 1);
  CHECK(slurp(out / rows[1].photo) == second);
  const fs::path single = scratch.file("single");
  REQUIRE(run(std::string(MESHINV_CLI) + " dataset render " + assets.string() + " -o " +
              single.string() + " --views 3 --size 64 --seed 4 --photos " + photos.string() +
              " --quiet --threads 1") == 0);
  CHECK(slurp(single / rows[4].photo) == slurp(out / rows[4].photo));
  CHECK(slurp(single / rows[4].camera) == slurp(out / rows[4].camera));

  // Nothing renderable: the manifest still says why, and the exit status is an error.
  const fs::path broken_only = scratch.file("broken_only.csv"), none = scratch.file("none");
  std::ofstream(broken_only) << "id,source,axes,texture,split,note\n"
                             << "broken,broken/broken.obj,\"x,y,z\",,val,\n";
  CHECK(run(std::string(MESHINV_CLI) + " dataset render " + assets.string() + " -o " +
            none.string() + " --views 2 --size 32 --backgrounds plain --quiet --table " +
            broken_only.string()) == 1);
  const auto none_rows = dataset::read_dataset_manifest((none / "manifest.csv").string());
  REQUIRE(none_rows.size() == 2);
  CHECK(none_rows[0].status == "skipped");
}

int main(int argc, char** argv) {
  if (!fs::exists(fs::path(kAssets) / ".fetched-trigger-rally-data") ||
      !fs::exists(fs::path(kAssets) / ".fetched-assimp-testmodels") ||
      !fs::exists(fs::path(kAssets) / ".fetched-darknet")) {
    std::cerr << "asset tests: skipped, " << kAssets
              << " lacks trigger-rally-data, assimp-testmodels or darknet (scripts/fetch-assets.sh "
                 "--only PKG)\n";
    return 77;
  }
  doctest::Context context(argc, argv);
  return context.run();
}
