#include "geometry/camera_json.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "geometry/atomic_output.h"
#include "geometry/error.h"

namespace meshinv {
namespace {

std::vector<float> numbers(const nlohmann::json& value, const std::string& name, size_t min_count,
                           size_t max_count, const std::string& path) {
  if (!value.is_array() || value.size() < min_count || value.size() > max_count) {
    throw file_error(
        path, "camera field \"" + name + "\" must be an array of " + std::to_string(min_count) +
                  (min_count == max_count ? "" : " or " + std::to_string(max_count)) + " numbers");
  }
  std::vector<float> result;
  for (const nlohmann::json& x : value) {
    if (!x.is_number()) throw file_error(path, "camera field \"" + name + "\" has a non-number");
    result.push_back(x.get<float>());
  }
  return result;
}

}  // namespace

WeakPerspectiveCamera<float> read_camera_json(const std::string& path) {
  if (!std::filesystem::exists(path)) throw file_error(path, "no such file");
  std::ifstream in(path);
  nlohmann::json json;
  try {
    in >> json;
  } catch (const nlohmann::json::exception& e) {
    throw file_error(path, std::string("not valid JSON (") + e.what() + ")");
  }
  if (!json.is_object()) throw file_error(path, "a camera file must hold a JSON object");
  Eigen::Matrix<float, 7, 1> p;
  if (json.contains("camera")) {
    const std::vector<float> v = numbers(json["camera"], "camera", 7, 7, path);
    for (int i = 0; i < 7; ++i) p[i] = v[size_t(i)];
  } else {
    for (const char* field : {"scale", "translation", "rotation"}) {
      if (!json.contains(field)) {
        throw file_error(path, std::string("camera has no \"") + field +
                                   "\" (expected scale, translation [tx, ty], rotation "
                                   "[qw, qx, qy, qz], or camera [7 numbers])");
      }
    }
    if (!json["scale"].is_number()) throw file_error(path, "camera \"scale\" must be a number");
    const std::vector<float> t = numbers(json["translation"], "translation", 2, 3, path);
    const std::vector<float> q = numbers(json["rotation"], "rotation", 4, 4, path);
    p << json["scale"].get<float>(), t[0], t[1], q[0], q[1], q[2], q[3];
  }
  if (!p.allFinite()) throw file_error(path, "camera has a non-finite value");
  return WeakPerspectiveCamera<float>::from_vector(p);
}

void write_camera_json(const std::string& path, const WeakPerspectiveCamera<float>& camera) {
  const nlohmann::json json = {
      {"scale", camera.scale},
      {"translation", {camera.tx, camera.ty}},
      {"rotation",
       {camera.quaternion[0], camera.quaternion[1], camera.quaternion[2], camera.quaternion[3]}}};
  StagedOutput output;
  const std::string temporary = output.stage(path);
  {
    std::ofstream out(temporary);
    out << json.dump(2) << "\n";
    if (!out) throw file_error(path, "cannot write");
  }
  output.commit();
}

}  // namespace meshinv
