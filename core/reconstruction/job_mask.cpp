#include "core/reconstruction/job_mask.h"

#include <algorithm>

#include "core/segment/default_segmenter.h"
#include "geometry/error.h"

namespace meshinv::reconstruction {
namespace {

// A photo's alpha, as geometry/image_io reads it: the last of 2 or 4 channels.
bool has_transparency(const Image& photo) {
  if (photo.channels != 2 && photo.channels != 4) return false;
  for (size_t i = size_t(photo.channels) - 1; i < photo.pixels.size(); i += photo.channels) {
    if (photo.pixels[i] < 1.0f) return true;
  }
  return false;
}

Image rgb_of(const Image& photo) {
  if (photo.channels == 3) return photo;
  Image rgb(photo.width, photo.height, 3);
  for (int y = 0; y < photo.height; ++y) {
    for (int x = 0; x < photo.width; ++x) {
      for (int c = 0; c < 3; ++c) rgb.at(x, y, c) = photo.at(x, y, photo.channels < 3 ? 0 : c);
    }
  }
  return rgb;
}

}  // namespace

const char* mask_source_name(MaskSource source) {
  switch (source) {
    case MaskSource::given: return "given";
    case MaskSource::alpha: return "alpha";
    case MaskSource::segmented: return "segmented";
  }
  return "given";
}

void add_mask_origin_json(nlohmann::ordered_json& report, const MaskOrigin& origin) {
  report["mask_source"] = mask_source_name(origin.source);
  if (origin.source != MaskSource::segmented) return;
  report["segmentation"] = {{"segmenter", origin.segmenter},
                            {"threshold", origin.threshold},
                            {"component", "largest 8-connected component"},
                            {"components", origin.components},
                            {"object_fraction", origin.object_fraction},
                            {"border_fraction", origin.border_fraction},
                            {"warnings", origin.warnings},
                            {"mask", "mask.png"}};
}

segment::PhotoSegmenter& JobSegmenter::get() {
  const std::string path = model_ ? *model_ : segment::default_segmenter_path();
  if (!segmenter_ || path != path_) {
    segmenter_.reset();  // the old network's memory is given back before the new one is read
    segmenter_ = std::make_unique<segment::PhotoSegmenter>(path);
    path_ = path;
  }
  return *segmenter_;
}

JobMask read_job_mask(const std::string& photo, const std::optional<std::string>& mask,
                      JobSegmenter& segmenter) {
  JobMask result;
  if (mask) {
    result.images = read_photo_and_mask(photo, mask);
    return result;
  }
  const Image image = read_image(photo);
  if (has_transparency(image)) {
    // read_photo_and_mask checks the alpha silhouette as it checks a mask file.
    result.images = read_photo_and_mask(photo, std::nullopt);
    result.origin.source = MaskSource::alpha;
    return result;
  }
  segment::PhotoSegmenter* network = nullptr;
  try {
    network = &segmenter.get();
  } catch (const Error& error) {
    throw file_error(photo,
                     "has no mask (none given and no transparent pixel), so it is to be "
                     "segmented, but the segmenter cannot be loaded: " +
                         std::string(error.what()) +
                         "; fetch it with scripts/fetch-segmenter.sh, or give a mask instead "
                         "(--mask, the batch list's mask column, the filter's mask parameter)");
  }
  const segment::SegmentationOptions options;
  segment::PhotoSegmentation segmented = network->segment(image, photo, options);
  result.images.photo = rgb_of(image);
  result.images.mask = std::move(segmented.mask);
  MaskOrigin& origin = result.origin;
  origin.source = MaskSource::segmented;
  origin.segmenter = network->network().path();
  origin.threshold = options.threshold;
  origin.components = segmented.components;
  origin.object_fraction = segmented.object_fraction;
  origin.border_fraction = segmented.border_fraction;
  origin.warnings = std::move(segmented.warnings);
  return result;
}

}  // namespace meshinv::reconstruction
