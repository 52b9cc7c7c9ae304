#pragma once
// Which way a model's canonical frame faces: the object's up and front as signed canonical axes
// (docs/datasets.md: the car assets are canonicalised to up +z, front +y, left–right ±x, the
// template's mirror axis). A property of the model, stored in its file's metadata as "up_axis" and
// "front_axis" ("+z", "-y", …); files that lack them get the project's canonical frame, which is
// also the reference's: its turntable pose R0 = Rz(60°)·Ry(−90°) (method-reference §8) shows an
// up +z, front +y object side-on, front to the left. `reconstruct --frame upright` turns it so.
#include <Eigen/Core>
#include <map>
#include <string>

namespace meshinv::prior {

struct ModelAxes {
  Eigen::Vector3f up = Eigen::Vector3f::UnitZ();
  Eigen::Vector3f front = Eigen::Vector3f::UnitY();
};

// "+x", "-x", "+y", "-y", "+z" or "-z" for a signed unit axis.
std::string axis_name(const Eigen::Vector3f& axis);

// The metadata entries "up_axis" and "front_axis".
std::map<std::string, std::string> model_axes_metadata(const ModelAxes& axes);

// Reads "up_axis" and "front_axis" (each defaults to ModelAxes' value when absent). Throws
// meshinv::Error naming `where` and the key for a value that is not a signed axis, or for an up
// and a front that are not perpendicular.
ModelAxes model_axes_from_metadata(const std::map<std::string, std::string>& metadata,
                                   const std::string& where);

}  // namespace meshinv::prior
