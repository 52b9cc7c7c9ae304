#include "geometry/mesh_texture_path.h"

#include <doctest/doctest.h>

#include "geometry/error.h"

using namespace meshinv;

TEST_CASE("a mesh's texture is the given one, else the file's own beside the mesh") {
  MeshFile file;
  file.texture_file = "skin.png";
  CHECK(mesh_texture_path(file, "models/car.obj", std::string("other.png")) == "other.png");
  CHECK(mesh_texture_path(file, "models/car.obj", std::nullopt) == "models/skin.png");
  CHECK(mesh_texture_path(file, "car.obj", std::nullopt) == "skin.png");
  file.texture_file.clear();
  CHECK(mesh_texture_path(file, "car.obj", std::string("t.png")) == "t.png");
  CHECK_THROWS_WITH_AS(mesh_texture_path(file, "models/car.obj", std::nullopt),
                       "models/car.obj: names no texture; give one with --texture", Error);
}
