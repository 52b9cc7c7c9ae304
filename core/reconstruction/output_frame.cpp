#include "core/reconstruction/output_frame.h"

#include "geometry/error.h"

namespace meshinv::reconstruction {
namespace {

// (w, x, y, z) vector of the camera convention as an Eigen quaternion and back.
Eigen::Quaternionf quaternion(const Eigen::Vector4f& q) { return {q[0], q[1], q[2], q[3]}; }
Eigen::Vector4f vector(const Eigen::Quaternionf& q) { return {q.w(), q.x(), q.y(), q.z()}; }

}  // namespace

const char* output_frame_name(OutputFrame frame) {
  switch (frame) {
    case OutputFrame::upright:
      return "upright";
    case OutputFrame::photo:
      return "photo";
    case OutputFrame::canonical:
      break;
  }
  return "canonical";
}

OutputFrame parse_output_frame(const std::string& name) {
  for (const OutputFrame frame :
       {OutputFrame::upright, OutputFrame::photo, OutputFrame::canonical}) {
    if (name == output_frame_name(frame)) return frame;
  }
  throw Error("must be upright, photo or canonical, got \"" + name + "\"");
}

Eigen::Quaternionf output_frame_rotation(OutputFrame frame, const prior::ModelAxes& axes,
                                         const WeakPerspectiveCamera<float>& camera) {
  switch (frame) {
    case OutputFrame::upright: {
      // Rows: the canonical axes that become x, y (up) and z (front).
      Eigen::Matrix3f rows;
      rows.row(0) = axes.up.cross(axes.front).transpose();
      rows.row(1) = axes.up.transpose();
      rows.row(2) = axes.front.transpose();
      return Eigen::Quaternionf(rows);
    }
    case OutputFrame::photo: {
      // Camera space is NDC ⊙ (1, −1, −1) (geometry/camera.h): a half turn about x makes it NDC.
      const Eigen::Quaternionf to_ndc(0, 1, 0, 0);
      return to_ndc * quaternion(camera.quaternion).normalized();
    }
    case OutputFrame::canonical:
      break;
  }
  return Eigen::Quaternionf::Identity();
}

WeakPerspectiveCamera<float> camera_in_output_frame(const WeakPerspectiveCamera<float>& camera,
                                                    const Eigen::Quaternionf& rotation) {
  WeakPerspectiveCamera<float> written = camera;
  // Eigen's product is Hamilton's, the camera's convention; r̄ undoes the frame's rotation.
  written.quaternion = vector(quaternion(camera.quaternion) * rotation.conjugate());
  return written;
}

void rotate_mesh(Mesh& mesh, const Eigen::Quaternionf& rotation) {
  const Eigen::Matrix3f r = rotation.toRotationMatrix();
  for (const Mesh::VertexHandle v : mesh.vertices()) {
    const Mesh::Point& p = mesh.point(v);
    const Eigen::Vector3f q = r * Eigen::Vector3f(p[0], p[1], p[2]);
    mesh.set_point(v, Mesh::Point(q.x(), q.y(), q.z()));
  }
  mesh.update_normals();
}

}  // namespace meshinv::reconstruction
