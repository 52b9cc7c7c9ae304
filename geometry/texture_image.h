#pragma once
// Textures as the network and the renderer hold them (C×H×W, values in [−1, 1], row 0 = v = 1)
// and as image files (H×W×C in [0, 1], the top row first: the same orientation).
#include <algorithm>

#include "geometry/image_io.h"
#include "geometry/planar_map.h"

namespace meshinv {

// RGB texture map 2·x − 1 of an image's first three channels (grey images give three equal ones).
PlanarMap texture_from_image(const Image& image);

// Image value x/2 + 1/2 of a texture value x, clamped to [0, 1].
inline float image_value(float texture_value) {
  return std::clamp(0.5f * texture_value + 0.5f, 0.0f, 1.0f);
}

// The image of a texture map, texel by texel through image_value.
Image image_from_texture(const PlanarMap& texture);

}  // namespace meshinv
