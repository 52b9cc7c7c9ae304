#include "core/inversion/prepare_photo.h"

#include <algorithm>
#include <cmath>

#include "geometry/error.h"

namespace meshinv::inversion {
namespace {

// Bilinear sample with cv2's INTER_LINEAR convention for the crop: output pixel centre (x, y) maps
// to source (x0 + (x + 0.5)·step − 0.5, …); taps outside the source take `outside`.
void resize_crop(const Image& source, const CropBox& crop, float outside, Image& target) {
  const double step = crop.side / double(target.width);
  for (int y = 0; y < target.height; ++y) {
    const double sy = crop.y0 + (y + 0.5) * step - 0.5;
    const int y_low = int(std::floor(sy));
    const float fy = float(sy - y_low);
    for (int x = 0; x < target.width; ++x) {
      const double sx = crop.x0 + (x + 0.5) * step - 0.5;
      const int x_low = int(std::floor(sx));
      const float fx = float(sx - x_low);
      for (int c = 0; c < target.channels; ++c) {
        const int source_channel = std::min(c, source.channels - 1);
        auto tap = [&](int tx, int ty) {
          if (tx < 0 || ty < 0 || tx >= source.width || ty >= source.height) return outside;
          return source.at(tx, ty, source_channel);
        };
        const float top = (1 - fx) * tap(x_low, y_low) + fx * tap(x_low + 1, y_low);
        const float bottom = (1 - fx) * tap(x_low, y_low + 1) + fx * tap(x_low + 1, y_low + 1);
        target.at(x, y, c) = (1 - fy) * top + fy * bottom;
      }
    }
  }
}

// Photo NDC → crop NDC: x' = a·x + bx, y' = a·y + by (pixel centres map to pixel centres), from
// the two windows: photo NDC → photo pixel → crop NDC.
struct CropMap {
  double a = 1, bx = 0, by = 0;
};

CropMap crop_map(const PreparedPhoto& prepared) {
  const NdcWindow photo = photo_window(prepared.photo_width, prepared.photo_height);
  const NdcWindow crop = crop_window(prepared);
  const double a = photo.width / crop.width;
  return {a, (photo.width + 2 * (photo.x0 - crop.x0)) / crop.width - 1,
          1 - (photo.height + 2 * (photo.y0 - crop.y0)) / crop.height};
}

}  // namespace

PreparedPhoto prepare_photo(const Image& photo, const Image& mask, int size) {
  if (size < 8) throw Error("inversion image size must be at least 8, got " + std::to_string(size));
  if (photo.width != mask.width || photo.height != mask.height) {
    throw Error("the photo is " + std::to_string(photo.width) + "x" + std::to_string(photo.height) +
                " but the mask is " + std::to_string(mask.width) + "x" +
                std::to_string(mask.height) + ": they must have the same size");
  }
  if (photo.channels < 1 || mask.channels < 1 || photo.width == 0 || photo.height == 0) {
    throw Error("the photo or the mask is empty");
  }
  int x_min = mask.width, y_min = mask.height, x_max = -1, y_max = -1;
  size_t foreground = 0;
  for (int y = 0; y < mask.height; ++y) {
    for (int x = 0; x < mask.width; ++x) {
      if (!(mask.at(x, y, 0) > kMaskThreshold)) continue;
      ++foreground;
      x_min = std::min(x_min, x), x_max = std::max(x_max, x);
      y_min = std::min(y_min, y), y_max = std::max(y_max, y);
    }
  }
  if (foreground == 0) throw Error("the mask has no foreground pixel: nothing to reconstruct");
  if (foreground == size_t(mask.width) * size_t(mask.height)) {
    throw Error("the mask covers the whole frame: it gives no silhouette to fit");
  }
  // CMR's peturb_bbox (pad by pad_frac of the box size on each side) and square_bbox.
  const double width = x_max - x_min + 1, height = y_max - y_min + 1;
  const double left = x_min - kBoxPadding * width, right = x_max + kBoxPadding * width;
  const double top = y_min - kBoxPadding * height, bottom = y_max + kBoxPadding * height;
  const double side = std::max(right - left, bottom - top) + 1;
  PreparedPhoto prepared;
  prepared.photo_width = photo.width;
  prepared.photo_height = photo.height;
  prepared.crop = {0.5 * (left + right + 1) - 0.5 * side, 0.5 * (top + bottom + 1) - 0.5 * side,
                   side};
  prepared.image = Image(size, size, 3);
  resize_crop(photo, prepared.crop, 1.0f, prepared.image);
  Image binary(mask.width, mask.height, 1);
  for (int y = 0; y < mask.height; ++y) {
    for (int x = 0; x < mask.width; ++x) {
      binary.at(x, y, 0) = mask.at(x, y, 0) > kMaskThreshold ? 1.0f : 0.0f;
    }
  }
  prepared.mask = Image(size, size, 1);
  resize_crop(binary, prepared.crop, 0.0f, prepared.mask);
  bool any = false;
  for (float& m : prepared.mask.pixels) {
    m = m > kTargetMaskThreshold ? 1.0f : 0.0f;
    any = any || m > 0;
  }
  if (!any) {
    throw Error("the mask is too thin to survive resizing to " + std::to_string(size) + "x" +
                std::to_string(size));
  }
  return prepared;
}

NdcWindow crop_window(const PreparedPhoto& prepared) {
  return {prepared.crop.x0, prepared.crop.y0, prepared.crop.side, prepared.crop.side};
}

NdcWindow photo_window(int width, int height) {
  const double side = std::min(width, height);
  return {0.5 * (width - side), 0.5 * (height - side), side, side};
}

WeakPerspectiveCamera<float> camera_in_crop(const WeakPerspectiveCamera<float>& photo_camera,
                                            const PreparedPhoto& prepared) {
  const CropMap map = crop_map(prepared);
  WeakPerspectiveCamera<float> camera = photo_camera;
  camera.scale = float(map.a * photo_camera.scale);
  camera.tx = float(map.a * photo_camera.tx + map.bx);
  camera.ty = float(map.a * photo_camera.ty - map.by);  // NDC y = −(y_cam + ty)
  return camera;
}

WeakPerspectiveCamera<float> camera_in_photo(const WeakPerspectiveCamera<float>& crop_camera,
                                             const PreparedPhoto& prepared) {
  const CropMap map = crop_map(prepared);
  WeakPerspectiveCamera<float> camera = crop_camera;
  camera.scale = float(crop_camera.scale / map.a);
  camera.tx = float((crop_camera.tx - map.bx) / map.a);
  camera.ty = float((crop_camera.ty + map.by) / map.a);
  return camera;
}

}  // namespace meshinv::inversion
