#include "geometry/surface_visibility.h"

#include <embree3/rtcore.h>

#include <algorithm>

namespace meshinv {

float visibility_tolerance(const EmbreeScene& ndc_scene, float relative) {
  return relative * (ndc_scene.upper() - ndc_scene.lower()).norm();
}

std::vector<unsigned char> unoccluded_in_ndc(const EmbreeScene& ndc_scene,
                                             const MatrixX3fR& ndc_points, float tolerance) {
  constexpr int kPacket = 16;
  const Eigen::Index count = ndc_points.rows();
  std::vector<unsigned char> visible(size_t(count), 0);
  if (ndc_scene.face_count() == 0) {
    std::fill(visible.begin(), visible.end(), 1);
    return visible;
  }
  // Rays start one unit in front of the nearest vertex: nothing of the mesh lies behind the origin.
  const float origin_z = ndc_scene.upper().z() + 1.0f;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  for (Eigen::Index first = 0; first < count; first += kPacket) {
    alignas(64) RTCRay16 rays;
    alignas(64) int valid[kPacket];
    const int lanes = int(std::min<Eigen::Index>(kPacket, count - first));
    for (int k = 0; k < kPacket; ++k) {
      valid[k] = k < lanes ? -1 : 0;
      const Eigen::Index i = first + std::min(k, lanes - 1);
      rays.org_x[k] = ndc_points(i, 0);
      rays.org_y[k] = ndc_points(i, 1);
      rays.org_z[k] = origin_z;
      rays.dir_x[k] = rays.dir_y[k] = 0.0f;
      rays.dir_z[k] = -1.0f;
      rays.tnear[k] = 0.0f;
      // Occluders count only strictly before the point (minus the tolerance); a point in front of
      // the tolerance window is trivially visible (tfar ≤ tnear: Embree reports no hit).
      rays.tfar[k] = std::max(0.0f, origin_z - ndc_points(i, 2) - tolerance);
      rays.mask[k] = ~0u;
      rays.flags[k] = 0;
      rays.time[k] = 0.0f;
      rays.id[k] = unsigned(k);
    }
    rtcOccluded16(valid, ndc_scene.handle(), &context, &rays);
    // rtcOccluded sets tfar to −inf for an occluded ray.
    for (int k = 0; k < lanes; ++k) visible[size_t(first + k)] = rays.tfar[k] >= 0.0f ? 1 : 0;
  }
  return visible;
}

}  // namespace meshinv
