#include "geometry/camera_json.h"

#include <doctest/doctest.h>

#include <filesystem>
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

TEST_CASE("camera values no camera has are refused naming the file and the field (F9, F12)") {
  const test::ScratchFolder folder;
  auto message = [&](const std::string& scale, const std::string& translation,
                     const std::string& rotation) {
    std::ofstream(folder.file("c.json")) << R"({"scale": )" << scale << R"(, "translation": )"
                                         << translation << R"(, "rotation": )" << rotation << "}";
    try {
      read_camera_json(folder.file("c.json"));
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string q = "[0.6124, 0.3536, -0.6124, 0.3536]";
  CHECK(message("0.7", "[0.05, -0.03]", q).empty());
  CHECK(message("0.3", "[-1, 1]", "[1, 0, 0, 0]").empty());
  for (const char* scale : {"0", "-0.9", "1e-30", "1e30"}) {
    INFO(scale);
    CHECK(message(scale, "[0, 0]", q).find("c.json: camera \"scale\" must be in") !=
          std::string::npos);
  }
  CHECK(message("0.7", "[1e30, 0]", q).find("c.json: camera \"translation\"") != std::string::npos);
  CHECK(message("0.7", "[0, 0]", "[0, 0, 0, 0]").find("c.json: camera \"rotation\"") !=
        std::string::npos);
  CHECK(message("0.7", "[0, 0]", "[1e-30, 0, 0, 0]").find("c.json: camera \"rotation\"") !=
        std::string::npos);
  CHECK(message("1e39", "[0, 0]", q).find("c.json: camera \"scale\" must be in") !=
        std::string::npos);

  // A folder given as the camera (F12) is a user error naming it, not a stream failure.
  const std::string path = folder.file("cameras");
  std::filesystem::create_directory(path);
  CHECK_THROWS_WITH_AS(read_camera_json(path), (path + ": is not a file").c_str(), Error);
}
