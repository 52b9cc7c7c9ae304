// meshinv segment: a photo's object mask from IS-Net (core/segment/photo_segmentation.h).
#include <chrono>
#include <iostream>

#include "core/segment/default_segmenter.h"
#include "core/segment/photo_segmentation.h"
#include "geometry/atomic_output.h"
#include "geometry/error.h"
#include "geometry/image_io.h"
#include "tools/arguments.h"
#include "tools/commands.h"

namespace meshinv::cli {
namespace {

const std::vector<OptionSpec> kOptions = {
    {"output", true, "the mask: the chosen object white on black, the photo's size (PNG, ...)"},
    {"threshold", true, "probability above which a pixel is the object's (default 0.5)"},
    {"soft", true, "also write IS-Net's probability map (grey levels, the photo's size)"},
    {"model", true,
     "segmenter model (default: $MESHINV_SEGMENTER, else the one scripts/fetch-segmenter.sh "
     "writes)"},
    {"help", false, "show this help"},
};

}  // namespace

int run_segment_command(int argc, char** argv) {
  const Arguments args(argc, argv, 2, kOptions);
  if (printed_help(args,
                   "usage: meshinv segment photo.jpg -o mask.png [--threshold 0.5] "
                   "[--soft soft.png]\n",
                   kOptions)) {
    return 0;
  }
  if (args.positionals().size() != 1) throw Error("give exactly one photo");
  const std::string photo_path = args.positionals()[0];
  const std::string output = args.require("output");
  segment::SegmentationOptions options;
  options.threshold = float(args.get_number("threshold", 0.5, 1e-6, 1.0 - 1e-6));
  const auto soft = args.get("soft");
  const std::string model =
      args.has("model") ? *args.get("model") : segment::default_segmenter_path();

  const auto start = std::chrono::steady_clock::now();
  const Image photo = read_image(photo_path);
  segment::PhotoSegmenter segmenter(model);
  const segment::PhotoSegmentation result = segmenter.segment(photo, photo_path, options);
  // Mask and probability map appear together or not at all.
  StagedOutput staged;
  write_image(staged, output, result.mask);
  if (soft) write_image(staged, *soft, result.probability);
  staged.commit();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  for (const std::string& warning : result.warnings) std::cerr << "warning: " << warning << "\n";
  std::cout << "wrote " << output << (soft ? " and " + *soft : std::string()) << ": the object is "
            << 100.0 * result.object_fraction << " % of the " << photo.width << "x" << photo.height
            << " photo (" << result.components << (result.components == 1 ? " piece" : " pieces")
            << " above " << options.threshold << "), " << seconds << " s\n";
  return 0;
}

}  // namespace meshinv::cli
