#pragma once
// Images and masks through OpenImageIO (PNG, JPEG, TIFF, EXR and whatever else OIIO reads).
#include <optional>
#include <string>
#include <vector>

#include "geometry/atomic_output.h"
#include "geometry/image.h"

namespace meshinv {

// Throws meshinv::Error naming `path` if it is missing, unreadable or not an image format, or if
// its header claims a side over 16384 pixels or over 2^28 values (width x height x channels):
// the size is checked before the pixels are allocated.
Image read_image(const std::string& path);

// Writes `image` atomically (temporary file, then rename); the format follows the extension.
// PNG/JPEG/TIFF get 8 bits per channel (values clamped to [0, 1]), EXR half floats. Throws
// meshinv::Error naming `path` when any write fails (a full disk among them): nothing appears.
void write_image(const std::string& path, const Image& image);

// The same, staged in `output`: the image appears at `path` when `output` commits, together with
// the other files staged there.
void write_image(StagedOutput& output, const std::string& path, const Image& image);

// A mask pixel with a value above this is foreground.
inline constexpr float kMaskThreshold = 0.5f;

// Single-channel mask from a mask file: its first channel (masks are grey or black/white RGB).
Image read_mask(const std::string& path);

// The alpha channel of `image` as a mask. Throws meshinv::Error naming `path` without alpha.
Image alpha_mask(const Image& image, const std::string& path);

// The smallest silhouette read_photo_and_mask accepts. The inversion crops the mask's bounding
// box and scales it to 256², so a silhouette of a few pixels becomes a blocky square that says
// nothing about the object's shape (a 1-pixel mask was reconstructed without complaint).
inline constexpr int kMinMaskPixels = 16;

struct PhotoAndMask {
  Image photo;  // RGB (alpha dropped)
  Image mask;   // one channel
};

// The photo and its silhouette, from `mask_path` or else the photo's alpha channel. Throws
// meshinv::Error naming the file when the sizes differ or the mask has fewer than
// kMinMaskPixels foreground pixels (none among them).
PhotoAndMask read_photo_and_mask(const std::string& photo_path,
                                 const std::optional<std::string>& mask_path);

// The same pair from a photo already read (`photo_path` names it in messages) and a mask from
// elsewhere (`mask_name`: its file, or the photo's when it is the photo's alpha or segmented from
// it): the photo dropped to RGB, the same checks.
PhotoAndMask checked_photo_and_mask(const Image& photo, const std::string& photo_path, Image mask,
                                    const std::string& mask_name);

// Whether `image` has an alpha channel (the last of 2 or 4) with a pixel below 1.
bool has_transparency(const Image& image);

}  // namespace meshinv
