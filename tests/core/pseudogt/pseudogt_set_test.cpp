// The pseudo-GT set format in one place: the manifest writer and reader round trip, the reader's
// refusals naming the file and the line, and the mesh map file.
#include "core/pseudogt/pseudogt_set.h"

#include <doctest/doctest.h>

#include <fstream>

#include "core/pseudogt/mesh_map_file.h"
#include "geometry/error.h"
#include "geometry/npy.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::pseudogt;

namespace {

void write_text(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::string error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const Error& error) {
    return error.what();
  }
  return "";
}

}  // namespace

TEST_CASE("pseudo-GT manifest: the writer's rows read back, skipped rows with only their reason") {
  test::ScratchFolder folder;
  const std::string path = folder.file("manifest.csv");
  const std::vector<PseudoGtRow> rows = {
      finished_row("car_0001", "car", 2, 0.912345678, 0.25),
      skipped_row("car_0002", "car", 2, "cam.json: scale 1e+30, \"absurd\""),
  };
  write_pseudogt_manifest(path, path, rows);
  std::ifstream in(path);
  std::string header;
  std::getline(in, header);
  CHECK(header ==
        "id,asset,class,texture,mesh_map,camera,photo,mask,fit_iou,visible_fraction,status,reason");

  const std::vector<PseudoGtRow> back = read_pseudogt_manifest(path);
  REQUIRE(back.size() == 2);
  CHECK(back[0].ok);
  CHECK(back[0].id == "car_0001");
  CHECK(back[0].class_index == 2);
  CHECK(back[0].texture == "items/car_0001/texture.png");
  CHECK(back[0].mesh_map == "items/car_0001/mesh_map.npy");
  CHECK(back[0].mask == "items/car_0001/mask.png");
  CHECK(back[0].fit_iou == doctest::Approx(0.912346).epsilon(1e-9));  // written with 6 digits
  CHECK(back[0].visible_fraction == 0.25);
  CHECK(back[0].line == 2);
  CHECK_FALSE(back[1].ok);
  CHECK(back[1].reason == rows[1].reason);  // the quoting survives
  CHECK(back[1].texture.empty());
  CHECK(back[1].line == 3);
}

TEST_CASE("pseudo-GT manifest: the reader names the file and the line of a bad row") {
  test::ScratchFolder folder;
  const std::string path = folder.file("manifest.csv");
  const std::string header =
      "id,asset,class,texture,mesh_map,camera,photo,mask,fit_iou,visible_fraction,status,reason\n";
  write_text(path, "id,texture\nx,y\n");
  CHECK(error_of([&] { read_pseudogt_manifest(path); }).find(path + ": header must be") == 0);
  write_text(path, header + "a,b,0,t.png,m.npy,c.json,p.png,k.png,1,0.5,maybe,\n");
  CHECK(error_of([&] { read_pseudogt_manifest(path); }) ==
        path + ": line 2: status must be ok or skipped, got \"maybe\"");
  write_text(path, header + "a,b,-1,t.png,m.npy,c.json,p.png,k.png,1,0.5,ok,\n");
  CHECK(error_of([&] { read_pseudogt_manifest(path); }) ==
        path + ": line 2: class \"-1\" is not a non-negative integer");
  write_text(path, header + "a,b,0,t.png,,c.json,p.png,k.png,1,0.5,ok,\n");
  CHECK(error_of([&] { read_pseudogt_manifest(path); }) == path + ": line 2: empty mesh_map path");
  write_text(path, header + "a,b,0,t.png,m.npy,c.json,p.png,k.png,high,0.5,ok,\n");
  CHECK(error_of([&] { read_pseudogt_manifest(path); }) ==
        path + ": line 2: fit_iou \"high\" is not a number");
}

TEST_CASE("mesh map file: 3 × 32 × 32 round trip, other shapes and non-finite values refused") {
  test::ScratchFolder folder;
  const std::string path = folder.file("mesh_map.npy");
  PlanarMap map(3, kMeshMapSize, kMeshMapSize);
  for (Eigen::Index i = 0; i < map.values.size(); ++i) map.values[i] = 0.001f * float(i);
  write_mesh_map(path, map);
  CHECK(read_mesh_map(path).values == map.values);

  write_npy(path, {{3, 16, 16}, std::vector<float>(768, 0.0f)});
  CHECK(error_of([&] { read_mesh_map(path); }) == path + ": mesh map must have shape (3, 32, 32)");
  map.values[5] = std::numeric_limits<float>::quiet_NaN();
  write_mesh_map(path, map);
  CHECK(error_of([&] { read_mesh_map(path); }) == path + ": mesh map is not finite");
}
