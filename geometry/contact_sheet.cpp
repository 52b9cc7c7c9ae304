#include "geometry/contact_sheet.h"

#include <string>

#include "geometry/error.h"

namespace meshinv {

Image contact_sheet(const std::vector<Image>& images, int columns, int gap, float background) {
  if (images.empty() || columns <= 0) throw Error("contact sheet: no images");
  const Image& first = images.front();
  for (const Image& image : images) {
    if (image.width != first.width || image.height != first.height ||
        image.channels != first.channels) {
      throw Error("contact sheet: images differ in size (" + std::to_string(image.width) + "x" +
                  std::to_string(image.height) + " vs " + std::to_string(first.width) + "x" +
                  std::to_string(first.height) + ")");
    }
  }
  const int rows = (int(images.size()) + columns - 1) / columns;
  Image sheet(columns * first.width + (columns + 1) * gap, rows * first.height + (rows + 1) * gap,
              first.channels);
  std::fill(sheet.pixels.begin(), sheet.pixels.end(), background);
  for (size_t i = 0; i < images.size(); ++i) {
    const int x0 = gap + int(i % size_t(columns)) * (first.width + gap);
    const int y0 = gap + int(i / size_t(columns)) * (first.height + gap);
    for (int y = 0; y < first.height; ++y) {
      for (int x = 0; x < first.width; ++x) {
        for (int c = 0; c < first.channels; ++c)
          sheet.at(x0 + x, y0 + y, c) = images[i].at(x, y, c);
      }
    }
  }
  return sheet;
}

}  // namespace meshinv
