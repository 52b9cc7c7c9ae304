#include "geometry/embree_scene.h"

#include <embree3/rtcore.h>

#include <string>

#include "geometry/error.h"

namespace meshinv {
namespace {

// Embree reports errors through a callback; we keep the first message and throw it after the call.
void record_error(void* user, RTCError, const char* message) {
  auto* text = static_cast<std::string*>(user);
  if (text->empty()) *text = message ? message : "unknown Embree error";
}

void throw_if_failed(RTCDevice device, std::string& recorded, const char* what) {
  if (rtcGetDeviceError(device) == RTC_ERROR_NONE && recorded.empty()) return;
  const std::string message = recorded.empty() ? "unknown error" : recorded;
  recorded.clear();
  throw Error(std::string("Embree: ") + what + " failed: " + message);
}

}  // namespace

EmbreeScene::EmbreeScene(const MatrixX3fR& vertices, const MatrixX3iR& faces)
    : vertex_count_(int(vertices.rows())), face_count_(int(faces.rows())) {
  for (Eigen::Index i = 0; i < faces.size(); ++i) {
    if (faces.data()[i] < 0 || faces.data()[i] >= vertex_count_) {
      throw Error("Embree scene: face " + std::to_string(i / 3) + " refers to vertex " +
                  std::to_string(faces.data()[i]) + " of " + std::to_string(vertex_count_));
    }
  }
  // One thread: Embree's TBB workers otherwise keep spinning after a commit and slow the
  // OpenMP work that follows (build-notes, pitfall 5); our callers parallelise over items.
  device_ = rtcNewDevice("threads=1");
  if (!device_) throw Error("Embree: cannot create a device");
  rtcSetDeviceErrorFunction(device_, record_error, &embree_error_);
  scene_ = rtcNewScene(device_);
  // Without the dynamic flag a commit after rtcUpdateGeometryBuffer rebuilt the whole BVH: the
  // "refit" cost as much as a new scene (449 vs 423 µs CPU for 1920 faces; 36 µs with it).
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_DYNAMIC);
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_LOW);
  geometry_ = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
  rtcSetGeometryBuildQuality(geometry_, RTC_BUILD_QUALITY_REFIT);
  // Embree may read 16 bytes at the last vertex: one float of padding.
  vertex_buffer_ = static_cast<float*>(rtcSetNewGeometryBuffer(geometry_, RTC_BUFFER_TYPE_VERTEX, 0,
                                                               RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                               size_t(vertex_count_) + 1));
  auto* index_buffer = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geometry_, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                              3 * sizeof(unsigned), size_t(face_count_)));
  throw_if_failed(device_, embree_error_, "allocating the mesh buffers");
  for (Eigen::Index i = 0; i < faces.size(); ++i) index_buffer[i] = unsigned(faces.data()[i]);
  copy_vertices(vertices);
  rtcCommitGeometry(geometry_);
  rtcAttachGeometry(scene_, geometry_);
  commit();
}

EmbreeScene::~EmbreeScene() {
  if (geometry_) rtcReleaseGeometry(geometry_);
  if (scene_) rtcReleaseScene(scene_);
  if (device_) rtcReleaseDevice(device_);
}

void EmbreeScene::copy_vertices(const MatrixX3fR& vertices) {
  if (vertices.rows() != vertex_count_) {
    throw Error("Embree scene: " + std::to_string(vertices.rows()) + " vertices for a scene of " +
                std::to_string(vertex_count_));
  }
  if (vertex_count_ > 0 && !vertices.allFinite()) {
    throw Error("Embree scene: a vertex position is not finite");
  }
  std::copy_n(vertices.data(), vertices.size(), vertex_buffer_);
  if (vertex_count_ > 0) {
    lower_ = vertices.colwise().minCoeff().transpose();
    upper_ = vertices.colwise().maxCoeff().transpose();
  }
}

void EmbreeScene::set_vertices(const MatrixX3fR& vertices) {
  copy_vertices(vertices);
  rtcUpdateGeometryBuffer(geometry_, RTC_BUFFER_TYPE_VERTEX, 0);
  rtcCommitGeometry(geometry_);
  commit();
}

void EmbreeScene::commit() {
  rtcCommitScene(scene_);
  throw_if_failed(device_, embree_error_, "building the scene");
}

}  // namespace meshinv
