#include "core/evaluation/item_evaluation.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>

#include "core/evaluation/fid_protocol.h"
#include "core/evaluation/item_features.h"
#include "core/evaluation/item_input.h"
#include "core/evaluation/item_record.h"
#include "core/reconstruction/reconstruction_job.h"
#include "core/reconstruction/staging_folder.h"
#include "geometry/contact_sheet.h"
#include "geometry/elapsed.h"
#include "geometry/error.h"

namespace meshinv::evaluation {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

// The job of a row: its photo, its mask unless the run takes the photo's own (--mask auto), the
// dataset camera (of the whole photo) unless the run estimates it, the row's class for a model that has classes (the manifest gives 0 for a
// one-category set; the baseline and unconditional models take none).
reconstruction::ReconstructionJob item_job(const reconstruction::ReconstructionMethod& method,
                                           const dataset::DatasetRow& row, const fs::path& root,
                                           const ItemSettings& settings) {
  reconstruction::ReconstructionJob job;
  job.photo = (root / row.photo).string();
  if (settings.dataset_mask) job.mask = (root / row.mask).string();
  if (settings.dataset_camera) {
    job.camera = reconstruction::JobCamera::from_file(reconstruction::CameraFrame::photo,
                                                      (root / row.camera).string());
  }
  if (method.kind() == inversion::InversionMethod::gan_inversion &&
      method.model().config.class_count > 0) {
    job.class_index = row.class_index;
  }
  job.class_source = "the manifest's class column";
  return job;
}

// The metric pictures of an item, staged into `staging`: all 24 novel views, and the grid row
// (input, the reconstruction in the input view — overlay.png's opaque render —, three views of
// the reconstruction, the same three of the asset).
void stage_pictures(reconstruction::StagingFolder& staging,
                    const inversion::InversionResult& result,
                    const reconstruction::InputView& input_view, const NovelViewComparison& views) {
  std::vector<Image> all = views.reconstruction_pictures;
  all.insert(all.end(), views.reference_pictures.begin(), views.reference_pictures.end());
  write_image(staging.file("novel_views.png"),
              contact_sheet(all, int(views.reconstruction_pictures.size())));
  std::vector<Image> grid_row = {result.input.image, input_view.picture};
  for (const int v : kGridViews) grid_row.push_back(views.reconstruction_pictures[size_t(v)]);
  for (const int v : kGridViews) grid_row.push_back(views.reference_pictures[size_t(v)]);
  write_image(staging.file("grid_row.png"), contact_sheet(grid_row, 8));
}

// Every file an item folder may hold (the reconstruction's, the metric pictures, the features,
// item.json), item.json its done marker: a redone item replaces an earlier attempt's files.
reconstruction::FolderContents item_folder_contents() {
  reconstruction::FolderContents contents = reconstruction::reconstruction_folder_contents();
  for (const char* file : {"novel_views.png", "grid_row.png", kItemFeaturesFile, kItemRecordFile}) {
    contents.files.push_back(file);
  }
  contents.done_marker = kItemRecordFile;
  return contents;
}

struct ItemTimes {
  double read = 0, write = 0, inception = 0;
};

Json item_record(const reconstruction::ReconstructionMethod& method, const dataset::DatasetRow& row,
                 const ItemSettings& settings, const inversion::InversionResult& result,
                 const ReconstructionMetrics& scores, const Json& inception, const ItemTimes& times,
                 Clock::time_point start) {
  Json record;
  record["method"] = inversion::inversion_method_name(method.kind());
  record["id"] = row.id;
  record["asset"] = row.asset;
  record["split"] = row.split;
  record["class"] = row.class_index;
  record["photo"] = row.photo;
  record["camera_source"] = settings.dataset_camera ? "dataset" : "estimated";
  record["mask_source"] = settings.dataset_mask ? "dataset" : "automatic";
  record["metrics"] = metrics_json(scores);
  if (!inception.is_null()) record["inception"] = inception;
  record["warnings"] = result.warnings;
  const MetricTimings& t = scores.seconds;
  record["seconds"] = {{"read", times.read},
                       {"prepare", result.timings.prepare},
                       {"camera", result.timings.camera},
                       {"initialisation", result.timings.initialisation},
                       {"optimisation", result.timings.optimisation},
                       {"write", times.write},
                       {"mask_metrics", t.mask},
                       {"surface_metrics", t.surface},
                       {"voxel_iou", t.voxels},
                       {"novel_views", t.views},
                       {"inception_features", times.inception},
                       {"total", seconds_since(start)}};
  return record;
}

}  // namespace

Json evaluate_item(reconstruction::ReconstructionMethod& method, const MeshArrays& template_arrays,
                   const dataset::DatasetRow& row, const std::string& root,
                   const std::string& folder, ItemSettings& settings) {
  const auto start = Clock::now();
  ItemTimes times;
  const ItemInput input = read_item_input(root, row);
  times.read = seconds_since(start);

  reconstruction::StagingFolder staging(folder, item_folder_contents());
  const auto job_start = Clock::now();
  const reconstruction::JobOutcome outcome = reconstruction::stage_reconstruction_job(
      method, item_job(method, row, root, settings), settings.output, staging,
      {{}, settings.cancellation});
  const inversion::InversionResult& result = outcome.result;
  // The job's time beyond the method's phases: writing the reconstruction's files.
  times.write = std::max(0.0, seconds_since(job_start) - result.timings.total);
  const ReconstructionMetrics scores =
      evaluate_reconstruction(result, outcome.written.texture, template_arrays,
                              method.options().quaternion_mode, input.truth, settings.metrics);
  stage_pictures(staging, result, outcome.written.input_view, scores.views);
  Json inception;
  if (settings.fid) {
    const auto inception_start = Clock::now();
    const Eigen::MatrixXf features =
        settings.fid->network.features(fid_pictures(result, scores.views));
    write_item_features(staging.file(kItemFeaturesFile), features);
    inception = settings.fid->identity();
    inception["features"] = kItemFeaturesFile;
    times.inception = seconds_since(inception_start);
  }
  Json record = item_record(method, row, settings, result, scores, inception, times, start);
  record["metrics"]["input_view"] =
      reconstruction::input_view_json(outcome.written.input_view.fidelity);
  std::ofstream json(staging.file(kItemRecordFile));
  json << record.dump(2) << "\n";
  json.close();
  if (!json) throw file_error((fs::path(folder) / kItemRecordFile).string(), "cannot be written");
  // One commit: the item appears whole, item.json (its done marker) last, or not at all.
  staging.commit();
  return record;
}

}  // namespace meshinv::evaluation
