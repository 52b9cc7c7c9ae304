#pragma once
// A UV checker texture for looking at a template: 16 × 16 cells whose hue goes once round the
// colour wheel along u (so the seam at u = 0 ≡ 1 is continuous) and whose brightness follows v
// (dark south, light north), so orientation, seam and poles can be read off any render.
#include "geometry/image_io.h"

namespace meshinv {

Image make_uv_checker(int size);

}  // namespace meshinv
