#include "geometry/camera_json.h"

#include <doctest/doctest.h>

#include <fstream>

#include "geometry/error.h"
#include "tests/test_support.h"

using namespace meshinv;

TEST_CASE("camera JSON round-trips and accepts the reference's 7-vector") {
  const test::ScratchFolder folder;
  WeakPerspectiveCamera<float> camera;
  camera.scale = 0.61f;
  camera.tx = -0.2f;
  camera.ty = 0.125f;
  camera.quaternion = Eigen::Vector4f(0.9f, 0.1f, -0.3f, 0.2f);  // not unit: kept as is
  write_camera_json(folder.file("camera.json"), camera);
  CHECK(read_camera_json(folder.file("camera.json")).to_vector() == camera.to_vector());

  std::ofstream(folder.file("vector.json"))
      << R"({"camera": [0.61, -0.2, 0.125, 0.9, 0.1, -0.3, 0.2]})";
  CHECK(read_camera_json(folder.file("vector.json")).to_vector() == camera.to_vector());
  std::ofstream(folder.file("xyz.json"))
      << R"({"scale": 0.61, "translation": [-0.2, 0.125, 3.0], "rotation": [0.9, 0.1, -0.3, 0.2]})";
  CHECK(read_camera_json(folder.file("xyz.json")).to_vector() == camera.to_vector());
}

TEST_CASE("bad camera files name the file and the field") {
  const test::ScratchFolder folder;
  auto message = [&](const std::string& text) {
    std::ofstream(folder.file("c.json")) << text;
    try {
      read_camera_json(folder.file("c.json"));
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK(message("[1, 2]").find("JSON object") != std::string::npos);
  CHECK(message(R"({"scale": 1, "translation": [0, 0]})").find("\"rotation\"") !=
        std::string::npos);
  CHECK(message(R"({"scale": "big", "translation": [0, 0], "rotation": [1, 0, 0, 0]})")
            .find("\"scale\"") != std::string::npos);
  CHECK(message(R"({"camera": [1, 2, 3]})").find("7") != std::string::npos);
  CHECK(message("{").find("c.json: not valid JSON") != std::string::npos);
}
