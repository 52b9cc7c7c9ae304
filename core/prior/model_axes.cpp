#include "core/prior/model_axes.h"

#include <cmath>

#include "geometry/error.h"

namespace meshinv::prior {
namespace {

constexpr char kUpKey[] = "up_axis";
constexpr char kFrontKey[] = "front_axis";

Eigen::Vector3f parse_axis(const std::map<std::string, std::string>& metadata, const char* key,
                           const Eigen::Vector3f& fallback, const std::string& where) {
  const auto it = metadata.find(key);
  if (it == metadata.end()) return fallback;
  const std::string& text = it->second;
  if (text.size() == 2 && (text[0] == '+' || text[0] == '-') && text[1] >= 'x' && text[1] <= 'z') {
    Eigen::Vector3f axis = Eigen::Vector3f::Zero();
    axis[text[1] - 'x'] = text[0] == '+' ? 1.0f : -1.0f;
    return axis;
  }
  throw file_error(where, std::string("model metadata \"") + key + "\" = \"" + text +
                              "\" is not one of +x, -x, +y, -y, +z, -z");
}

}  // namespace

std::string axis_name(const Eigen::Vector3f& axis) {
  Eigen::Index index = 0;
  axis.cwiseAbs().maxCoeff(&index);
  return std::string(axis[index] < 0 ? "-" : "+") + char('x' + index);
}

std::map<std::string, std::string> model_axes_metadata(const ModelAxes& axes) {
  return {{kUpKey, axis_name(axes.up)}, {kFrontKey, axis_name(axes.front)}};
}

ModelAxes model_axes_from_metadata(const std::map<std::string, std::string>& metadata,
                                   const std::string& where) {
  ModelAxes axes;
  axes.up = parse_axis(metadata, kUpKey, axes.up, where);
  axes.front = parse_axis(metadata, kFrontKey, axes.front, where);
  if (std::abs(axes.up.dot(axes.front)) > 0.5f) {
    throw file_error(where, "model metadata \"up_axis\" (" + axis_name(axes.up) +
                                ") and \"front_axis\" (" + axis_name(axes.front) +
                                ") must be perpendicular");
  }
  return axes;
}

}  // namespace meshinv::prior
