#pragma once
// Which photo pixels a camera's NDC square spans: the whole photo, a crop box
// (core/inversion/prepare_photo.h) or the isotropic frame of a non-square photo. The header
// keeps to C++14 for the MeshLab plugin's facade.

namespace meshinv {

// NDC [−1, 1]² spans photo columns [x0, x0 + width), rows [y0, y0 + height): the centre of
// pixel (col, row) sits at NDC x = 2(col + 0.5 − x0)/width − 1, y = 1 − 2(row + 0.5 − y0)/height,
// and NDC (x, y) at pixel (x0 + (x + 1)/2·width − 0.5, y0 + (1 − y)/2·height − 0.5).
// {0, 0, W, H} is the whole photo (method-reference §3); a window may extend past the photo.
struct NdcWindow {
  double x0 = 0, y0 = 0, width = 0, height = 0;
};

// The window of a whole width × height photo, {0, 0, width, height}.
inline NdcWindow whole_photo_window(int width, int height) {
  return {0, 0, double(width), double(height)};
}

}  // namespace meshinv
