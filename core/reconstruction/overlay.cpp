#include "core/reconstruction/overlay.h"

#include <array>

#include "geometry/contact_sheet.h"

namespace meshinv::reconstruction {
namespace {

constexpr std::array<float, 3> kBoth = {0.2f, 0.8f, 0.2f};
constexpr std::array<float, 3> kPhotoOnly = {0.9f, 0.1f, 0.1f};
constexpr std::array<float, 3> kRenderOnly = {0.1f, 0.3f, 1.0f};

}  // namespace

Image overlay_picture(const Image& photo, const Image& photo_mask, const InputView& view) {
  Image render(photo.width, photo.height, 3), blend = render, difference = render;
  Image crop = render;
  for (int y = 0; y < photo.height; ++y) {
    for (int x = 0; x < photo.width; ++x) {
      const bool rendered = view.mask.at(x, y, 0) >= 0.5f;
      const bool masked = photo_mask.at(x, y, 0) >= 0.5f;
      const std::array<float, 3> none = {0, 0, 0};
      const std::array<float, 3>& cover =
          rendered ? (masked ? kBoth : kRenderOnly) : (masked ? kPhotoOnly : none);
      for (int c = 0; c < 3; ++c) {
        const float p = photo.at(x, y, c), r = view.picture.at(x, y, c);
        crop.at(x, y, c) = p;
        render.at(x, y, c) = r;
        blend.at(x, y, c) = rendered ? 0.5f * (p + r) : p;
        difference.at(x, y, c) = cover[size_t(c)];
      }
    }
  }
  return contact_sheet({crop, render, blend, difference}, kOverlayPanels);
}

}  // namespace meshinv::reconstruction
