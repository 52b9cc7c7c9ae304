#pragma once
// Image resampling for output textures (OpenImageIO's filtered resize: a Lanczos-like filter
// that anti-aliases when shrinking).
#include "geometry/image_io.h"

namespace meshinv::reconstruction {

// `image` resampled to width × height, channels kept. Throws meshinv::Error for a size below 1
// or for an empty image.
Image resize_image(const Image& image, int width, int height);

}  // namespace meshinv::reconstruction
