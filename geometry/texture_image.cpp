#include "geometry/texture_image.h"

namespace meshinv {

PlanarMap texture_from_image(const Image& image) {
  PlanarMap texture(3, image.height, image.width);
  for (int c = 0; c < 3; ++c) {
    const int source = image.channels >= 3 ? c : 0;
    for (int y = 0; y < image.height; ++y) {
      for (int x = 0; x < image.width; ++x)
        texture.at(c, y, x) = 2.0f * image.at(x, y, source) - 1.0f;
    }
  }
  return texture;
}

Image image_from_texture(const PlanarMap& texture) {
  Image image(texture.width, texture.height, texture.channels);
  for (int c = 0; c < texture.channels; ++c) {
    for (int y = 0; y < texture.height; ++y) {
      for (int x = 0; x < texture.width; ++x) {
        image.at(x, y, c) = image_value(texture.at(c, y, x));
      }
    }
  }
  return image;
}

}  // namespace meshinv
