#include "core/dataset/backgrounds.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "geometry/error.h"

namespace meshinv::dataset {

namespace fs = std::filesystem;

BackgroundKind parse_background_kind(const std::string& text) {
  if (text == "plain") return BackgroundKind::plain;
  if (text == "photos") return BackgroundKind::photos;
  if (text == "mixed") return BackgroundKind::mixed;
  throw Error("backgrounds '" + text + "': choose plain, photos or mixed");
}

Backgrounds::Backgrounds(BackgroundKind kind, const std::vector<std::string>& photo_files)
    : kind_(kind) {
  if (kind == BackgroundKind::plain) return;
  if (photo_files.empty()) {
    throw Error(
        "backgrounds: no photos found (scripts/fetch-assets.sh fetches some into "
        "data/assets/backgrounds/), or use --backgrounds plain");
  }
  for (const std::string& file : photo_files) {
    photos_.push_back(read_image(file));
    names_.push_back(fs::path(file).filename().string());
  }
}

Image Backgrounds::draw(int size, std::mt19937& rng, std::string* description) const {
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const bool photo =
      kind_ == BackgroundKind::photos || (kind_ == BackgroundKind::mixed && unit(rng) < 0.5f);
  Image image(size, size, 3);
  if (!photo) {
    const float r = unit(rng), g = unit(rng), b = unit(rng);
    for (size_t p = 0; p < size_t(size) * size_t(size); ++p) {
      image.pixels[3 * p] = r;
      image.pixels[3 * p + 1] = g;
      image.pixels[3 * p + 2] = b;
    }
    if (description) *description = "plain";
    return image;
  }
  const size_t index = std::min(photos_.size() - 1, size_t(unit(rng) * float(photos_.size())));
  const Image& source = photos_[index];
  const float shorter = float(std::min(source.width, source.height));
  const float side = shorter * (0.3f + 0.7f * unit(rng));
  const float x0 = (float(source.width) - side) * unit(rng);
  const float y0 = (float(source.height) - side) * unit(rng);
  const bool mirror = unit(rng) < 0.5f;
  const float step = side / float(size);
  for (int y = 0; y < size; ++y) {
    // Pixel centres of the crop, bilinear between the source's pixel centres.
    const float sy =
        std::clamp(y0 + (float(y) + 0.5f) * step - 0.5f, 0.0f, float(source.height - 1));
    const int iy = std::min(int(sy), source.height - 2 < 0 ? 0 : source.height - 2);
    const float wy = source.height > 1 ? sy - float(iy) : 0.0f;
    const int iy1 = std::min(iy + 1, source.height - 1);
    for (int x = 0; x < size; ++x) {
      const int xx = mirror ? size - 1 - x : x;
      const float sx =
          std::clamp(x0 + (float(xx) + 0.5f) * step - 0.5f, 0.0f, float(source.width - 1));
      const int ix = std::min(int(sx), source.width - 2 < 0 ? 0 : source.width - 2);
      const float wx = source.width > 1 ? sx - float(ix) : 0.0f;
      const int ix1 = std::min(ix + 1, source.width - 1);
      for (int c = 0; c < 3; ++c) {
        const int ch = std::min(c, source.channels - 1);
        image.at(x, y, c) =
            (1 - wx) * (1 - wy) * source.at(ix, iy, ch) + wx * (1 - wy) * source.at(ix1, iy, ch) +
            (1 - wx) * wy * source.at(ix, iy1, ch) + wx * wy * source.at(ix1, iy1, ch);
      }
    }
  }
  if (description) *description = "photo " + names_[index];
  return image;
}

std::vector<std::string> find_background_photos(const std::string& folder) {
  std::vector<std::string> files;
  if (!fs::is_directory(folder)) return files;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(folder)) {
    std::string ext = entry.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    if (entry.is_regular_file() && (ext == ".png" || ext == ".jpg" || ext == ".jpeg")) {
      files.push_back(entry.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace meshinv::dataset
