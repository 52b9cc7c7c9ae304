#include "core/evaluation/reconstruction_metrics.h"

#include <chrono>

#include "core/evaluation/camera_alignment.h"
#include "core/render/renderer.h"
#include "geometry/elapsed.h"

namespace meshinv::evaluation {
namespace {

using Clock = std::chrono::steady_clock;

// The dataset mask as 0/1 (8-bit PNG masks read as [0, 1]).
Image binary_mask(const Image& mask) {
  Image binary(mask.width, mask.height, 1);
  for (int y = 0; y < mask.height; ++y) {
    for (int x = 0; x < mask.width; ++x) {
      binary.at(x, y, 0) = mask.at(x, y, 0) > kMaskThreshold ? 1.0f : 0.0f;
    }
  }
  return binary;
}

}  // namespace

ReconstructionMetrics evaluate_reconstruction(const inversion::InversionResult& result,
                                              const PlanarMap& texture,
                                              const MeshArrays& reconstruction, QuaternionMode mode,
                                              const GroundTruth& truth,
                                              const ReconstructionMetricsOptions& options) {
  ReconstructionMetrics metrics;
  auto start = Clock::now();
  metrics.mask_iou_input = result.mask_iou;
  render::RenderSettings settings;
  settings.width = truth.mask.width;
  settings.height = truth.mask.height;
  settings.soft_silhouette = false;
  settings.threads = options.views.threads;
  render::Renderer renderer(settings);
  MeshArrays mesh = reconstruction;
  mesh.vertices = result.vertices;
  const WeakPerspectiveCamera<float> photo_camera = camera_in_photo(result.camera, result.input);
  const Image& rendered =
      renderer.render(project(photo_camera, result.vertices, mode), mesh, result.texture).hard_mask;
  metrics.mask_iou_ground_truth = inversion::mask_iou(binary_mask(truth.mask), rendered);
  metrics.seconds.mask = seconds_since(start);

  start = Clock::now();
  const WeakPerspectiveCamera<float> truth_in_crop =
      inversion::camera_in_crop(truth.camera, result.input);
  metrics.aligned_vertices = align_by_cameras(result.vertices, result.camera, mode, truth_in_crop);
  mesh.vertices = metrics.aligned_vertices;
  metrics.surface = metrics::compare_surfaces(mesh.vertices, mesh.faces, truth.mesh.vertices,
                                              truth.mesh.faces, options.surface);
  metrics.seconds.surface = seconds_since(start);

  start = Clock::now();
  metrics.voxels =
      metrics::voxel_iou(mesh.vertices, mesh.faces, "reconstruction", truth.mesh.vertices,
                         truth.mesh.faces, "asset", options.voxel_resolution);
  metrics.seconds.voxels = seconds_since(start);

  start = Clock::now();
  metrics.views = compare_novel_views(mesh, texture, truth.mesh, truth.texture,
                                      Eigen::Vector3f::Zero(), options.views);
  metrics.seconds.views = seconds_since(start);
  return metrics;
}

nlohmann::ordered_json metrics_json(const ReconstructionMetrics& metrics) {
  nlohmann::ordered_json j;
  j["mask_iou_input"] = metrics.mask_iou_input;
  j["mask_iou_ground_truth"] = metrics.mask_iou_ground_truth;
  j["chamfer_l2"] = metrics.surface.chamfer_l2;
  j["chamfer_reconstruction_to_asset"] = metrics.surface.a_to_b;
  j["chamfer_asset_to_reconstruction"] = metrics.surface.b_to_a;
  nlohmann::ordered_json fscores = nlohmann::ordered_json::array();
  for (const metrics::FscoreAt& f : metrics.surface.fscores) {
    fscores.push_back({{"threshold", f.threshold},
                       {"precision", f.precision},
                       {"recall", f.recall},
                       {"fscore", f.fscore}});
  }
  j["fscores"] = fscores;
  nlohmann::ordered_json voxels;
  voxels["computed"] = metrics.voxels.computed;
  voxels["resolution"] = metrics.voxels.resolution;
  if (metrics.voxels.computed) {
    voxels["iou"] = metrics.voxels.iou;
    // Only when both insides are exact (closed surfaces), so that a summary can keep them apart.
    if (!metrics.voxels.approximate) voxels["iou_exact"] = metrics.voxels.iou;
    voxels["approximate"] = metrics.voxels.approximate;
    voxels["method_reconstruction"] = metrics.voxels.a_method;
    voxels["method_asset"] = metrics.voxels.b_method;
    if (!metrics.voxels.note.empty()) voxels["note"] = metrics.voxels.note;
    voxels["inside_reconstruction"] = metrics.voxels.inside_a;
    voxels["inside_asset"] = metrics.voxels.inside_b;
    voxels["intersection"] = metrics.voxels.intersection;
    voxels["union"] = metrics.voxels.united;
  } else {
    voxels["reason"] = metrics.voxels.reason;
  }
  j["voxel_iou"] = voxels;
  nlohmann::ordered_json views;
  views["psnr"] = metrics.views.psnr;
  views["ssim"] = metrics.views.ssim;
  views["mask_iou"] = metrics.views.mask_iou;
  nlohmann::ordered_json per_view = nlohmann::ordered_json::array();
  for (const ViewComparison& v : metrics.views.views) {
    per_view.push_back({{"azimuth", v.azimuth_degrees},
                        {"psnr", v.psnr},
                        {"ssim", v.ssim},
                        {"mask_iou", v.mask_iou}});
  }
  views["per_view"] = per_view;
  j["novel_views"] = views;
  j["seconds"] = {{"mask", metrics.seconds.mask},
                  {"surface", metrics.seconds.surface},
                  {"voxels", metrics.seconds.voxels},
                  {"views", metrics.seconds.views}};
  return j;
}

}  // namespace meshinv::evaluation
