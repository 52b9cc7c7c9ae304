#include "core/reconstruction/job_mask.h"

#include "core/inversion/phase_profile.h"
#include "core/segment/default_segmenter.h"
#include "geometry/error.h"

namespace meshinv::reconstruction {

const char* mask_source_name(MaskSource source) {
  switch (source) {
    case MaskSource::given:
      return "given";
    case MaskSource::alpha:
      return "alpha";
    case MaskSource::segmented:
      return "segmented";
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
                            {"mask", "mask.png"},
                            {"seconds", origin.seconds},
                            {"model_load_seconds", origin.load_seconds}};
  report["timings_seconds"]["segmentation"] = origin.seconds;
  report["cpu_seconds"]["segmentation"] = origin.cpu_seconds;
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
    result.images = checked_photo_and_mask(image, photo, alpha_mask(image, photo), photo);
    result.origin.source = MaskSource::alpha;
    return result;
  }
  const inversion::Stopwatch watch;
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
  const double load_seconds = watch.wall();
  const segment::SegmentationOptions options;
  segment::PhotoSegmentation segmented = network->segment(image, photo, options);
  result.images = checked_photo_and_mask(image, photo, std::move(segmented.mask), photo);
  MaskOrigin& origin = result.origin;
  origin.source = MaskSource::segmented;
  origin.segmenter = network->network().path();
  origin.threshold = options.threshold;
  origin.components = segmented.components;
  origin.object_fraction = segmented.object_fraction;
  origin.border_fraction = segmented.border_fraction;
  origin.warnings = std::move(segmented.warnings);
  origin.seconds = watch.wall();
  origin.cpu_seconds = watch.cpu();
  origin.load_seconds = load_seconds;
  return result;
}

}  // namespace meshinv::reconstruction
