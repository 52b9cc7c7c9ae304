#pragma once
// An Embree 3 scene of one triangle mesh, for ray queries (RAII over Embree's device, scene and
// geometry handles; Embree errors become meshinv::Error).
//
// Construction builds the BVH (~1–2 ms for 5k triangles here). The topology is fixed for the
// scene's life; set_vertices() after a deformation only refits the BVH (~0.1 ms for 5k triangles,
// build-notes), so one scene serves every frame of a deforming mesh or every photo fitted with the
// same template. Queries from several threads on one committed scene are safe; set_vertices() is
// not, while queries run.
#include <string>

#include "geometry/mesh_arrays.h"

struct RTCDeviceTy;
struct RTCSceneTy;
struct RTCGeometryTy;

namespace meshinv {

class EmbreeScene {
 public:
  // `vertices` #V by 3, `faces` #F by 3 indices into them. Throws meshinv::Error for an index out
  // of range, a non-finite position, or an Embree failure.
  EmbreeScene(const MatrixX3fR& vertices, const MatrixX3iR& faces);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  // New positions for the same #V vertices; refits the BVH. Throws meshinv::Error on another
  // vertex count or a non-finite position.
  void set_vertices(const MatrixX3fR& vertices);

  // The committed scene, for rtcIntersect / rtcOccluded calls.
  RTCSceneTy* handle() const { return scene_; }
  int vertex_count() const { return vertex_count_; }
  int face_count() const { return face_count_; }
  // Axis-aligned bounds of the current vertices (lower, upper corners).
  const Eigen::Vector3f& lower() const { return lower_; }
  const Eigen::Vector3f& upper() const { return upper_; }

 private:
  void copy_vertices(const MatrixX3fR& vertices);
  void commit();

  RTCDeviceTy* device_ = nullptr;
  RTCSceneTy* scene_ = nullptr;
  RTCGeometryTy* geometry_ = nullptr;
  float* vertex_buffer_ = nullptr;  // owned by the geometry
  std::string embree_error_;        // set by Embree's error callback
  int vertex_count_ = 0, face_count_ = 0;
  Eigen::Vector3f lower_ = Eigen::Vector3f::Zero(), upper_ = Eigen::Vector3f::Zero();
};

}  // namespace meshinv
