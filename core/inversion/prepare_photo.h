#pragma once
// Pre-processing of a photo and its mask for inversion (method-reference §9): the mask's bounding
// box, padded by 5 % of its size on every side, made square about its centre, cropped (outside the
// photo: white for the photo, background for the mask) and resized bilinearly (cv2's INTER_LINEAR
// pixel-centre convention) to size × size. The resized mask is thresholded at 0.95 (§5).
#include "geometry/camera.h"
#include "geometry/image_io.h"
#include "geometry/ndc_window.h"

namespace meshinv::inversion {

inline constexpr float kBoxPadding = 0.05f;           // method-reference §9 (pad_frac, no jitter)
inline constexpr float kTargetMaskThreshold = 0.95f;  // method-reference §5 (resized mask > 0.95)
inline constexpr int kInversionImageSize = 256;       // method-reference §4 (inversion renders)

// The square crop in photo pixels: columns [x0, x0 + side), rows [y0, y0 + side); it may extend
// past the photo's borders.
struct CropBox {
  double x0 = 0, y0 = 0, side = 0;
};

struct PreparedPhoto {
  Image image;  // size × size × 3, RGB in [0, 1]
  Image mask;   // size × size × 1, 0 or 1
  CropBox crop;
  int photo_width = 0, photo_height = 0;
};

// Throws meshinv::Error when the photo and mask sizes differ, the photo has fewer than 3 channels
// (grey photos are expanded), the mask has no foreground pixel (value > kMaskThreshold) or every
// pixel is foreground (no silhouette to fit), or the resized mask is empty.
PreparedPhoto prepare_photo(const Image& photo, const Image& mask, int size = kInversionImageSize);

// The photo pixels that the crop's NDC spans: the crop box (resize_crop maps crop pixel centres
// onto it), so a point at crop NDC (x, y) lies at photo pixel
// (x0 + (x + 1)/2·side − 0.5, y0 + (1 − y)/2·side − 0.5), pixel centres at integers.
NdcWindow crop_window(const PreparedPhoto& prepared);

// The photo's own NDC frame, isotropic for any aspect ratio (PyTorch3D's convention): the shorter
// side spans [−1, 1] and the frame is centred, so a W × H photo with W > H spans x in
// [−W/H, W/H]. For square photos it is the whole photo, method-reference §3's frame.
NdcWindow photo_window(int width, int height);

// A camera of the whole photo (its NDC, photo_window) as the camera of the crop (the crop's NDC).
WeakPerspectiveCamera<float> camera_in_crop(const WeakPerspectiveCamera<float>& photo_camera,
                                            const PreparedPhoto& prepared);
// The inverse of camera_in_crop: a camera of the crop (its NDC, as the inversion returns it) as
// the camera of the whole photo (photo_window's NDC).
WeakPerspectiveCamera<float> camera_in_photo(const WeakPerspectiveCamera<float>& crop_camera,
                                             const PreparedPhoto& prepared);

}  // namespace meshinv::inversion
