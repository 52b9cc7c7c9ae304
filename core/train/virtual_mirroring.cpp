#include "core/train/virtual_mirroring.h"

#include "geometry/error.h"

namespace meshinv::train {

PlanarMap mirror_uv_map(const PlanarMap& map) {
  const int w = map.width;
  if (w % 2 != 0) throw Error("mirror_uv_map: the map width must be even");
  PlanarMap result(map.channels, map.height, w);
  for (int c = 0; c < map.channels; ++c) {
    for (int y = 0; y < map.height; ++y) {
      for (int x = 0; x < w; ++x) {
        result.at(c, y, x) = map.at(c, y, w - 1 - ((x - w / 2 + w) % w));
      }
    }
  }
  return result;
}

PlanarMap flip_image_horizontally(const PlanarMap& image) {
  PlanarMap result(image.channels, image.height, image.width);
  for (int c = 0; c < image.channels; ++c) {
    for (int y = 0; y < image.height; ++y) {
      for (int x = 0; x < image.width; ++x) {
        result.at(c, y, x) = image.at(c, y, image.width - 1 - x);
      }
    }
  }
  return result;
}

WeakPerspectiveCamera<float> mirror_camera(const WeakPerspectiveCamera<float>& camera) {
  WeakPerspectiveCamera<float> result = camera;
  result.tx = -camera.tx;
  result.quaternion[2] = -camera.quaternion[2];
  result.quaternion[3] = -camera.quaternion[3];
  return result;
}

}  // namespace meshinv::train
