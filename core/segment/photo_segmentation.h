#pragma once
// A photo's object mask from IS-Net (core/segment/isnet.h): the photo, of any size, resized to the
// network's 1024² (bilinear with half-pixel centres, as IS-Net's training data loader and the
// package's own pipeline resize), normalised, segmented, the probability map resized back to the
// photo, thresholded, and the object chosen as the largest 8-connected component. Warnings say
// when the result is doubtful; a photo with no object, or too small to hold one, is refused.
//
// `PhotoSegmenter` keeps the network and its buffers for a batch of photos (building one reads and
// widens 88 MB of weights, docs/segmentation.md).
#include <string>
#include <vector>

#include "core/segment/isnet.h"
#include "geometry/image.h"

namespace meshinv::segment {

// Photos with a side below this are refused: IS-Net sees every photo at 1024², and a silhouette
// from a few dozen pixels, blown up 16-fold, says little about the object's shape.
inline constexpr int kMinSegmentationSide = 64;
// A chosen object touching more than this fraction of the photo's border pixels is probably the
// background (or an object cut off by the frame): a warning.
inline constexpr double kBorderWarningFraction = 0.5;
// A second component at least this large relative to the chosen one is an object of its own:
// a warning (the mask keeps only the largest).
inline constexpr double kSecondPieceWarningRatio = 0.25;
// Fewer foreground pixels than this in the chosen object: no object found (the inversion needs at
// least kMinMaskPixels, geometry/image_io.h).
inline constexpr int kMinObjectPixels = 16;

struct SegmentationOptions {
  float threshold = 0.5f;  // probability above which a pixel is the object's, in (0, 1)
};

struct PhotoSegmentation {
  Image probability;                  // the photo's size, one channel: IS-Net's output resized back
  Image mask;                         // the photo's size, one channel, 0 or 1: the chosen component
  int components = 0;                 // 8-connected components above the threshold
  double object_fraction = 0.0;       // of the photo's pixels in the chosen component
  double border_fraction = 0.0;       // of the photo's border pixels in the chosen component
  std::vector<std::string> warnings;  // sentences for the user, empty when all looks right
};

class PhotoSegmenter {
 public:
  // Loads the model (see IsNet's errors); its input must be 1 × 3 × H × W with one output map.
  explicit PhotoSegmenter(const std::string& model_path);

  // photo: RGB or RGBA (alpha ignored), values in [0, 1]; `label` names it in messages. Throws
  // meshinv::Error naming `label` for a side below kMinSegmentationSide, a threshold outside
  // (0, 1), or no object (fewer than kMinObjectPixels pixels above the threshold, with the
  // highest probability seen).
  PhotoSegmentation segment(const Image& photo, const std::string& label,
                            const SegmentationOptions& options = {});

  const IsNet& network() const { return net_; }

 private:
  IsNet net_;
  nn::Tensor input_;
};

}  // namespace meshinv::segment
