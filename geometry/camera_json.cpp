#include "geometry/camera_json.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "geometry/atomic_output.h"
#include "geometry/error.h"

namespace meshinv {
namespace {

std::vector<double> numbers(const nlohmann::json& value, const std::string& name, size_t min_count,
                            size_t max_count, const std::string& path) {
  if (!value.is_array() || value.size() < min_count || value.size() > max_count) {
    throw file_error(
        path, "camera field \"" + name + "\" must be an array of " + std::to_string(min_count) +
                  (min_count == max_count ? "" : " or " + std::to_string(max_count)) + " numbers");
  }
  std::vector<double> result;
  for (const nlohmann::json& x : value) {
    if (!x.is_number()) throw file_error(path, "camera field \"" + name + "\" has a non-number");
    result.push_back(x.get<double>());
  }
  return result;
}

// Generous bounds around the data: reference cameras have scales of ~0.3-2 and translations
// within ~[-1, 1] NDC. A scale of 0 or below flattens or mirrors the mesh, and values far outside
// put it off-screen or below a pixel, so the inversion would only ever see an empty silhouette.
constexpr double kMinScale = 1e-4, kMaxScale = 1e4;
constexpr double kMaxTranslation = 1e4;
// A quaternion is normalised where it is used; one of (near) zero length has no direction.
constexpr double kMinQuaternionNorm = 1e-4, kMaxQuaternionNorm = 1e4;

std::string shown(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

void check_camera_values(const Eigen::Matrix<double, 7, 1>& p, const std::string& path) {
  const char* names[7] = {"scale",    "translation", "translation", "rotation",
                          "rotation", "rotation",    "rotation"};
  for (int i = 0; i < 7; ++i) {
    if (!std::isfinite(p[i])) {
      throw file_error(path, std::string("camera \"") + names[i] + "\" has a non-finite value");
    }
  }
  if (!(p[0] >= kMinScale && p[0] <= kMaxScale)) {
    throw file_error(path, "camera \"scale\" must be in [1e-4, 1e4], got " + shown(p[0]));
  }
  if (std::abs(p[1]) > kMaxTranslation || std::abs(p[2]) > kMaxTranslation) {
    throw file_error(path, "camera \"translation\" must be within [-1e4, 1e4]");
  }
  const double norm = p.tail<4>().norm();
  if (!(norm >= kMinQuaternionNorm && norm <= kMaxQuaternionNorm)) {
    throw file_error(path,
                     "camera \"rotation\" quaternion must have a length in [1e-4, 1e4] (a zero "
                     "quaternion is no rotation), got " +
                         shown(norm));
  }
}

}  // namespace

WeakPerspectiveCamera<float> read_camera_json(const std::string& path) {
  if (!std::filesystem::exists(path)) throw file_error(path, "no such file");
  if (!std::filesystem::is_regular_file(path)) throw file_error(path, "is not a file");
  std::ifstream in(path);
  if (!in) throw file_error(path, "cannot open");
  nlohmann::json json;
  try {
    in >> json;
  } catch (const nlohmann::json::exception& e) {
    throw file_error(path, std::string("not valid JSON (") + e.what() + ")");
  }
  if (!json.is_object()) throw file_error(path, "a camera file must hold a JSON object");
  Eigen::Matrix<double, 7, 1> p;
  if (json.contains("camera")) {
    const std::vector<double> v = numbers(json["camera"], "camera", 7, 7, path);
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
    const std::vector<double> t = numbers(json["translation"], "translation", 2, 3, path);
    const std::vector<double> q = numbers(json["rotation"], "rotation", 4, 4, path);
    p << json["scale"].get<double>(), t[0], t[1], q[0], q[1], q[2], q[3];
  }
  check_camera_values(p, path);
  return WeakPerspectiveCamera<float>::from_vector(p.cast<float>());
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
    out.close();  // the last flush is where a full disk shows
    if (!out) throw file_error(path, std::string("cannot write (") + std::strerror(errno) + ")");
  }
  output.commit();
}

}  // namespace meshinv
