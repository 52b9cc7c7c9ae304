#pragma once
// Textures as the network and the renderer hold them (C×H×W, values in [−1, 1], row 0 = v = 1)
// and as image files (H×W×C in [0, 1], the top row first: the same orientation).
#include "geometry/image_io.h"
#include "geometry/planar_map.h"

namespace meshinv {

// RGB texture map 2·x − 1 of an image's first three channels (grey images give three equal ones).
PlanarMap texture_from_image(const Image& image);

// Image x/2 + 1/2 of a texture map, clamped to [0, 1].
Image image_from_texture(const PlanarMap& texture);

}  // namespace meshinv
