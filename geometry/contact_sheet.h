#pragma once
// Several equally sized images side by side on a grid, for looking at many views at once.
#include <vector>

#include "geometry/image_io.h"

namespace meshinv {

// Row-major grid with `columns` columns and `gap` pixels of `background` between images. Throws
// meshinv::Error if the images are empty or differ in size or channel count.
Image contact_sheet(const std::vector<Image>& images, int columns, int gap = 4,
                    float background = 1.0f);

}  // namespace meshinv
