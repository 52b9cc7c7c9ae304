#pragma once
// Images and masks through OpenImageIO (PNG, JPEG, TIFF, EXR and whatever else OIIO reads).
#include <optional>
#include <string>
#include <vector>

#include "geometry/image.h"

namespace meshinv {

// Throws meshinv::Error naming `path` if it is missing, unreadable or not an image format.
Image read_image(const std::string& path);

// Writes `image` atomically (temporary file, then rename); the format follows the extension.
// PNG/JPEG/TIFF get 8 bits per channel (values clamped to [0, 1]), EXR half floats.
void write_image(const std::string& path, const Image& image);

// A mask pixel with a value above this is foreground.
inline constexpr float kMaskThreshold = 0.5f;

// Single-channel mask from a mask file: its first channel (masks are grey or black/white RGB).
Image read_mask(const std::string& path);

// The alpha channel of `image` as a mask. Throws meshinv::Error naming `path` without alpha.
Image alpha_mask(const Image& image, const std::string& path);

struct PhotoAndMask {
  Image photo;  // RGB (alpha dropped)
  Image mask;   // one channel
};

// The photo and its silhouette, from `mask_path` or else the photo's alpha channel. Throws
// meshinv::Error naming the file when the sizes differ or the mask has no foreground pixel.
PhotoAndMask read_photo_and_mask(const std::string& photo_path,
                                 const std::optional<std::string>& mask_path);

}  // namespace meshinv
