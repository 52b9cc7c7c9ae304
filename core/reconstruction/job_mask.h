#pragma once
// Where a reconstruction job's mask comes from (issue 20): a given mask file, else the photo's
// alpha channel when it is not fully opaque, else IS-Net (core/segment/photo_segmentation.h).
// Every front end (`meshinv reconstruct`, single and --batch, and the MeshLab facade) goes through
// read_job_mask from run_reconstruction_job, so the precedence and its report are the same; the
// segmenter is loaded once and kept by the ReconstructionMethod (JobSegmenter) for a whole batch.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/segment/photo_segmentation.h"
#include "geometry/image_io.h"

namespace meshinv::reconstruction {

enum class MaskSource { given, alpha, segmented };

// report.json's names: "given", "alpha", "segmented".
const char* mask_source_name(MaskSource source);

// The mask's origin, for report.json and the console.
struct MaskOrigin {
  MaskSource source = MaskSource::given;
  // When segmented: the model file, the threshold, how the object was chosen and the figures of
  // photo_segmentation.h, with its warnings.
  std::string segmenter;
  float threshold = 0.0f;
  int components = 0;
  double object_fraction = 0.0, border_fraction = 0.0;
  std::vector<std::string> warnings;
  // Wall and CPU seconds of the segmentation, the model's loading included when this photo loaded
  // it (load_seconds: the loading alone, 0 when a batch's earlier photo did).
  double seconds = 0.0, cpu_seconds = 0.0, load_seconds = 0.0;
};

// report.json's "mask_source" and, when segmented, its "segmentation" section and the
// segmentation's seconds in "timings_seconds" and "cpu_seconds" (whose totals include them).
void add_mask_origin_json(nlohmann::ordered_json& report, const MaskOrigin& origin);

// The segmenter of a run, loaded on the first photo that needs it (a run with masks never reads
// the 88 MB of weights) and kept for the next ones: loading takes about half a second, as long as
// a tenth of a segmentation (docs/performance.md).
class JobSegmenter {
 public:
  // The model file (`--segmenter`); none (the default): segment::default_segmenter_path().
  void set_model(const std::optional<std::string>& model) { model_ = model; }

  // Loads the model unless it is the one loaded already. Throws meshinv::Error naming the file
  // (or the places looked at) and scripts/fetch-segmenter.sh.
  segment::PhotoSegmenter& get();

 private:
  std::optional<std::string> model_;
  std::string path_;
  std::unique_ptr<segment::PhotoSegmenter> segmenter_;
};

struct JobMask {
  PhotoAndMask images;
  MaskOrigin origin;
};

// The photo and its mask by the precedence above, checked as read_photo_and_mask checks them.
// Throws meshinv::Error naming the photo or mask for bad input, for a photo in which the
// segmenter finds no object (with its reason), and, when the mask must be segmented but the
// weights are missing, saying so, naming scripts/fetch-segmenter.sh and that a mask may be given
// instead.
JobMask read_job_mask(const std::string& photo, const std::optional<std::string>& mask,
                      JobSegmenter& segmenter);

}  // namespace meshinv::reconstruction
