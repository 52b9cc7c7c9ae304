#pragma once
// overlay.png (issue 19): four panels of the crop's size side by side, so that a wrong colour or
// shape cannot hide: the photo crop | the opaque render with the solved camera (input_view.h) |
// a 50/50 blend of the two where the render covers the crop (the photo elsewhere) | the
// silhouette difference: green where both masks cover a pixel, red the photo's alone, blue the
// render's alone, black neither.
#include "core/reconstruction/input_view.h"
#include "geometry/image.h"

namespace meshinv::reconstruction {

inline constexpr int kOverlayPanels = 4;

// `photo`: the crop, RGB in [0, 1]; `photo_mask`: its mask (channel 0, inside ≥ 0.5).
Image overlay_picture(const Image& photo, const Image& photo_mask, const InputView& view);

}  // namespace meshinv::reconstruction
